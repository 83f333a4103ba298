/* Sorting 3000 pseudo-random integers (a 32-bit LCG) with a recursive
 * quicksort and with insertion sort; both results are verified sorted and
 * equal, and an order-dependent checksum is printed. Branch- and load/store-heavy. */
#include <gap8/runtime.h>

#include <stdint.h>

#define N 3000

static int32_t original[N], by_quicksort[N], by_insertion[N];

static uint32_t lcg_state = 12345;
static uint32_t lcg_next(void) {
    lcg_state = lcg_state * 1664525u + 1013904223u; /* Numerical Recipes */
    return lcg_state;
}

static void swap(int32_t* a, int32_t* b) {
    int32_t t = *a;
    *a = *b;
    *b = t;
}

/* Hoare partition around the median of three; recurses on the smaller side. */
static void quicksort(int32_t* a, int lo, int hi) {
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (a[mid] < a[lo]) swap(&a[mid], &a[lo]);
        if (a[hi] < a[lo]) swap(&a[hi], &a[lo]);
        if (a[hi] < a[mid]) swap(&a[hi], &a[mid]);
        int32_t pivot = a[mid];
        int i = lo - 1, j = hi + 1;
        for (;;) {
            do
                i++;
            while (a[i] < pivot);
            do
                j--;
            while (a[j] > pivot);
            if (i >= j) break;
            swap(&a[i], &a[j]);
        }
        if (j - lo < hi - j) {
            quicksort(a, lo, j);
            lo = j + 1;
        } else {
            quicksort(a, j + 1, hi);
            hi = j;
        }
    }
}

static void insertion_sort(int32_t* a, int n) {
    for (int i = 1; i < n; i++) {
        int32_t v = a[i];
        int j = i - 1;
        while (j >= 0 && a[j] > v) {
            a[j + 1] = a[j];
            j--;
        }
        a[j + 1] = v;
    }
}

static int is_sorted(const int32_t* a, int n) {
    for (int i = 1; i < n; i++) {
        if (a[i - 1] > a[i]) return 0;
    }
    return 1;
}

static uint32_t checksum(const int32_t* a, int n) {
    uint32_t sum = 0;
    for (int i = 0; i < n; i++)
        sum = sum * 31 + (uint32_t)a[i];
    return sum;
}

int main(void) {
    int64_t total = 0;
    for (int i = 0; i < N; i++) {
        /* Signed values in [-50000, 49999], with repeats, so that both signs and duplicates occur. */
        original[i] = (int32_t)((lcg_next() >> 8) % 100000) - 50000;
        by_quicksort[i] = by_insertion[i] = original[i];
        total += original[i];
    }
    printf("%d values, first %d %d %d, sum %lld, checksum 0x%08x\n", N, original[0], original[1], original[2],
           total, checksum(original, N));

    quicksort(by_quicksort, 0, N - 1);
    insertion_sort(by_insertion, N);

    int same = 1;
    for (int i = 0; i < N; i++)
        same &= by_quicksort[i] == by_insertion[i];
    int64_t sorted_total = 0;
    int duplicates = 0;
    for (int i = 0; i < N; i++) {
        sorted_total += by_quicksort[i];
        if (i > 0 && by_quicksort[i] == by_quicksort[i - 1]) duplicates++;
    }
    printf("quicksort: sorted %s, insertion sort: sorted %s, results equal %s\n",
           is_sorted(by_quicksort, N) ? "yes" : "NO", is_sorted(by_insertion, N) ? "yes" : "NO",
           same ? "yes" : "NO");
    printf("min %d, max %d, median %d, sum %lld, %d duplicates\n", by_quicksort[0], by_quicksort[N - 1],
           by_quicksort[N / 2], sorted_total, duplicates);
    printf("first 5: %d %d %d %d %d\n", by_quicksort[0], by_quicksort[1], by_quicksort[2], by_quicksort[3],
           by_quicksort[4]);
    printf("last 5: %d %d %d %d %d\n", by_quicksort[N - 5], by_quicksort[N - 4], by_quicksort[N - 3],
           by_quicksort[N - 2], by_quicksort[N - 1]);
    printf("sorted checksum 0x%08x\n", checksum(by_quicksort, N));
    return is_sorted(by_quicksort, N) && same && sorted_total == total ? 0 : 1;
}
