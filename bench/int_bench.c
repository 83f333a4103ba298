/* Integer benchmark for the simulator's speed (not a test): a mix of CRC-32,
 * sorting, integer matrix multiplication, a byte-stream state machine and
 * recursion, repeated until well over 50 million instructions have run. It
 * prints a checksum so that the work cannot be optimised away. */
#include <gap8/runtime.h>
#include <stdint.h>

#define N_SORT 256
#define N_MAT 16
#define ROUNDS 300

static uint32_t crc_table[256];
static int32_t sort_buf[N_SORT];
static int32_t mat_a[N_MAT][N_MAT], mat_b[N_MAT][N_MAT], mat_c[N_MAT][N_MAT];
static uint8_t stream[2048];

static uint32_t lcg(uint32_t* s) { return *s = *s * 1664525u + 1013904223u; }

static void crc_init(void) {
    for (uint32_t i = 0; i < 256; i++) {
        uint32_t c = i;
        for (int k = 0; k < 8; k++)
            c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        crc_table[i] = c;
    }
}

static uint32_t crc32(const uint8_t* p, int n) {
    uint32_t c = 0xFFFFFFFFu;
    for (int i = 0; i < n; i++)
        c = crc_table[(c ^ p[i]) & 0xFF] ^ (c >> 8);
    return ~c;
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

static void matmul(void) {
    for (int i = 0; i < N_MAT; i++)
        for (int j = 0; j < N_MAT; j++) {
            int32_t s = 0;
            for (int k = 0; k < N_MAT; k++)
                s += mat_a[i][k] * mat_b[k][j];
            mat_c[i][j] = s;
        }
}

static uint32_t state_machine(const uint8_t* p, int n) {
    uint32_t state = 0, count = 0;
    for (int i = 0; i < n; i++) {
        switch ((state + p[i]) & 7) {
        case 0: state = state * 3 + 1; break;
        case 1:
            state ^= p[i];
            count++;
            break;
        case 2: state = (state >> 1) | (state << 31); break;
        case 3: state += i; break;
        case 4: count += state & 3; break;
        case 5: state = ~state; break;
        case 6: state -= p[i] * 7; break;
        default: count ^= state; break;
        }
    }
    return state ^ count;
}

static uint32_t fib(uint32_t n) { return n < 2 ? n : fib(n - 1) + fib(n - 2); }

int main(void) {
    uint32_t seed = 12345, check = 0;
    crc_init();
    for (int i = 0; i < (int)sizeof stream; i++)
        stream[i] = (uint8_t)lcg(&seed);
    for (int r = 0; r < ROUNDS; r++) {
        for (int i = 0; i < N_SORT; i++)
            sort_buf[i] = (int32_t)lcg(&seed);
        insertion_sort(sort_buf, N_SORT);
        check += (uint32_t)sort_buf[r % N_SORT];
        for (int i = 0; i < N_MAT; i++)
            for (int j = 0; j < N_MAT; j++)
                mat_a[i][j] = (int32_t)(lcg(&seed) % 200) - 100, mat_b[i][j] = i - j;
        matmul();
        check += (uint32_t)mat_c[r % N_MAT][(r * 7) % N_MAT];
        check ^= crc32(stream, sizeof stream);
        stream[r] ^= (uint8_t)check;
        check += state_machine(stream, sizeof stream);
        check += fib(18);
    }
    printf("int_bench: %d rounds, checksum 0x%08x\n", ROUNDS, (unsigned)check);
    return 0;
}
