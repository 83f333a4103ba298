/* Every printf conversion, flag, width, precision and length modifier of the
 * runtime, with the edge values (0, INT_MIN, UINT_MAX, 64-bit extremes). The
 * output matches glibc's printf for the same calls (checked when the expected
 * file was made); "%p" of NULL is left out because glibc prints "(nil)". */
#include <gap8/runtime.h>

#include <limits.h>
#include <stdint.h>

static void integers(void) {
    printf("[%d] [%d] [%d] [%d] [%d]\n", 0, 1, -1, INT_MAX, INT_MIN);
    printf("[%i] [%i]\n", 12345, -12345);
    printf("[%u] [%u] [%u]\n", 0u, 42u, UINT_MAX);
    printf("[%x] [%X] [%x] [%X]\n", 0u, 0xdeadbeefu, 0xffffffffu, 0xabcdefu);
    printf("[%o] [%o] [%o]\n", 0u, 8u, 0xffffffffu);
    printf("[%5d] [%-5d] [%05d]\n", 42, 42, 42);
    printf("[%5d] [%-5d] [%05d]\n", -42, -42, -42);
    printf("[%+d] [%+d] [% d] [% d]\n", 5, -5, 5, -5);
    printf("[%.3d] [%.3d] [%8.3d] [%-8.3d] [%08.3d]\n", 7, -7, 7, -7, 7);
    printf("[%.0d] [%5.0d] [%.0x] [%#.0o]\n", 0, 0, 0u, 0u);
    printf("[%#x] [%#X] [%#o] [%#x] [%#o] [%#08x] [%#8x]\n", 255u, 255u, 8u, 0u, 0u, 255u, 255u);
    printf("[%*d] [%-*d] [%*d] [%.*d] [%.*d]\n", 6, 1, 6, 2, -6, 3, 4, 5, -1, 6);
    printf("[%1d] [%2d] [%12d]\n", INT_MIN, INT_MIN, INT_MIN);
}

static void lengths(void) {
    printf("[%ld] [%ld] [%lu] [%lx]\n", LONG_MAX, LONG_MIN, ULONG_MAX, 0x12345678ul);
    printf("[%lld] [%lld] [%llu]\n", LLONG_MAX, LLONG_MIN, ULLONG_MAX);
    printf("[%llx] [%llX] [%llo]\n", 0x0123456789abcdefull, 0xfedcba9876543210ull, ULLONG_MAX);
    printf("[%lld] [%lld] [%llu]\n", 4294967296ll, -4294967297ll, 10000000000000000000ull);
    printf("[%020lld] [%-20lld] [%+lld]\n", -1234567890123ll, 1234567890123ll, 99ll);
    printf("[%zu] [%zd] [%td] [%jd]\n", (size_t)123, (ptrdiff_t)-5, (ptrdiff_t)77, (intmax_t)-8);
}

/* Combinations the C standard defines but -Wformat flags: '-' overrides '0', '+'
 * overrides ' ', and hh/h convert the promoted int back to char/short. */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat"
static void overridden_flags_and_narrow_lengths(void) {
    printf("[%-05d] [%+ d] [%- 5d]\n", 42, 5, 5);
    printf("[%hhd] [%hhu] [%hd] [%hu] [%hhx] [%hhd]\n", 300, 300, 70000, 70000, 0x1ff, 0x80);
}
#pragma GCC diagnostic pop

static void chars_and_strings(void) {
    const char* null_str = 0;
    printf("[%c] [%3c] [%-3c] [%c]\n", 'A', 'b', 'c', '%');
    printf("[%s] [%10s] [%-10s] [%.3s] [%10.2s] [%-6.4s]\n", "hello", "right", "left", "truncate", "ab",
           "xyzzy");
    printf("[%s] [%8s]\n", null_str, null_str);
    printf("[%s] [%5s] [%.0s]\n", "", "", "gone");
    printf("[%.*s] [%*s]\n", 2, "abcdef", -4, "x");
    printf("[%%] [%5%] [100%%]\n");
}

static void pointers(void) {
    printf("[%p] [%p]\n", (void*)0x1c000000, (void*)0xdeadbeef);
    printf("[%12p] [%-12p]|\n", (void*)0x1234, (void*)0x1234);
}

static void snprintf_cases(void) {
    char buf[16];
    int n = snprintf(buf, sizeof buf, "%d-%s", 2024, "gap8");
    printf("snprintf fits: \"%s\" returned %d\n", buf, n);
    n = snprintf(buf, 8, "0123456789abcdef");
    printf("snprintf truncated: \"%s\" returned %d\n", buf, n);
    n = snprintf(buf, 1, "abc");
    printf("snprintf size 1: \"%s\" returned %d\n", buf, n);
    n = snprintf(0, 0, "%08x", 0xabcu);
    printf("snprintf size 0: returned %d\n", n);
    n = printf("count me\n");
    printf("printf returned %d\n", n);
    n = printf("%s%d%c\n", "ab", -3, 'z');
    printf("printf returned %d\n", n);
}

int main(void) {
    integers();
    lengths();
    overridden_flags_and_narrow_lengths();
    chars_and_strings();
    pointers();
    snprintf_cases();
    puts("puts adds a newline");
    putchar('o');
    putchar('k');
    putchar('\n');
    return 0;
}
