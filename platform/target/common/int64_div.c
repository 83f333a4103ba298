/* 64-bit division helpers that clang calls for `/` and `%` on 64-bit integers
 * on rv32 (the compiler-rt/libgcc versions are not installed for riscv32).
 * Restoring shift-subtract division; the 32-bit case uses divu/remu. Division
 * by zero gives what the RISC-V divu/remu instructions give: all ones, and the
 * dividend. */
#include <stdint.h>

uint64_t __udivmoddi4(uint64_t n, uint64_t d, uint64_t* rem);
uint64_t __udivdi3(uint64_t n, uint64_t d);
uint64_t __umoddi3(uint64_t n, uint64_t d);
int64_t __divdi3(int64_t n, int64_t d);
int64_t __moddi3(int64_t n, int64_t d);

uint64_t __udivmoddi4(uint64_t n, uint64_t d, uint64_t* rem) {
    uint64_t q = 0, r = 0;
    if (d == 0) {
        q = ~(uint64_t)0;
        r = n;
    } else if ((n >> 32) == 0 && (d >> 32) == 0) {
        q = (uint32_t)n / (uint32_t)d;
        r = (uint32_t)n % (uint32_t)d;
    } else {
        for (int bit = 63; bit >= 0; bit--) {
            uint64_t carry = r >> 63; /* r << 1 overflows only when d > 2^63; then r - d still fits */
            r = r << 1 | ((n >> bit) & 1);
            if (carry || r >= d) {
                r -= d;
                q |= (uint64_t)1 << bit;
            }
        }
    }
    if (rem) *rem = r;
    return q;
}

uint64_t __udivdi3(uint64_t n, uint64_t d) { return __udivmoddi4(n, d, 0); }

uint64_t __umoddi3(uint64_t n, uint64_t d) {
    uint64_t r;
    __udivmoddi4(n, d, &r);
    return r;
}

static uint64_t magnitude(int64_t v) { return v < 0 ? -(uint64_t)v : (uint64_t)v; }

int64_t __divdi3(int64_t n, int64_t d) {
    uint64_t q = __udivmoddi4(magnitude(n), magnitude(d), 0);
    if (d == 0) return -1;
    return (int64_t)((n < 0) != (d < 0) ? -q : q);
}

int64_t __moddi3(int64_t n, int64_t d) {
    uint64_t r;
    __udivmoddi4(magnitude(n), magnitude(d), &r);
    return (int64_t)(n < 0 ? -r : r); /* the remainder takes the dividend's sign */
}
