/* The memory and string functions that compilers emit calls to even in
 * freestanding code (struct copies, zeroed arrays), so every program has them. */
#include <gap8/runtime.h>

#include <stdint.h>

/* Word accesses to memory that is also accessed as bytes. */
typedef uint32_t __attribute__((may_alias)) word_t;

void* memcpy(void* dst, const void* src, size_t n) {
    unsigned char* d = dst;
    const unsigned char* s = src;
    /* Word copies when both pointers are word aligned: the common case in C code. */
    if ((((uintptr_t)d | (uintptr_t)s) & 3) == 0) {
        for (; n >= 4; n -= 4, d += 4, s += 4)
            *(word_t*)d = *(const word_t*)s;
    }
    while (n--)
        *d++ = *s++;
    return dst;
}

void* memmove(void* dst, const void* src, size_t n) {
    unsigned char* d = dst;
    const unsigned char* s = src;
    if (d == s || n == 0) return dst;
    if (d < s || d >= s + n) return memcpy(dst, src, n);
    while (n--)
        d[n] = s[n]; /* overlapping with dst above src: copy backwards */
    return dst;
}

void* memset(void* dst, int c, size_t n) {
    unsigned char* d = dst;
    if (((uintptr_t)d & 3) == 0 && n >= 4) {
        uint32_t word = (unsigned char)c * 0x01010101u;
        for (; n >= 4; n -= 4, d += 4)
            *(word_t*)d = word;
    }
    while (n--)
        *d++ = (unsigned char)c;
    return dst;
}

int memcmp(const void* a, const void* b, size_t n) {
    const unsigned char* x = a;
    const unsigned char* y = b;
    for (size_t i = 0; i < n; i++) {
        if (x[i] != y[i]) return x[i] < y[i] ? -1 : 1;
    }
    return 0;
}

size_t strlen(const char* s) {
    size_t n = 0;
    while (s[n])
        n++;
    return n;
}
