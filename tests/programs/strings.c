/* String and memory routines written here (byte loops and word-at-a-time
 * versions), checked against each other and against the runtime's, and
 * misaligned word and half-word accesses through packed structs (RI5CY
 * handles misaligned accesses in hardware; the compiler emits byte accesses
 * for packed fields, so misaligned lw/sw come from inline asm). */
#include <gap8/runtime.h>

#include <stdint.h>

/* Word accesses to memory that is also accessed as chars. */
typedef uint32_t __attribute__((may_alias)) word_t;

static size_t my_strlen(const char* s) {
    const char* p = s;
    while (*p)
        p++;
    return (size_t)(p - s);
}

/* Word-at-a-time strlen: finds a zero byte with the (x - 0x01010101) & ~x & 0x80808080 trick. */
static size_t word_strlen(const char* s) {
    const char* p = s;
    while ((uintptr_t)p & 3) {
        if (!*p) return (size_t)(p - s);
        p++;
    }
    const word_t* w = (const word_t*)(const void*)p;
    for (;;) {
        uint32_t v = *w;
        if ((v - 0x01010101u) & ~v & 0x80808080u) break;
        w++;
    }
    p = (const char*)w;
    while (*p)
        p++;
    return (size_t)(p - s);
}

static int my_strcmp(const char* a, const char* b) {
    while (*a && *a == *b) {
        a++;
        b++;
    }
    return (unsigned char)*a - (unsigned char)*b;
}

static void* my_memcpy(void* dst, const void* src, size_t n) {
    uint8_t* d = dst;
    const uint8_t* s = src;
    while (n--)
        *d++ = *s++;
    return dst;
}

static char* my_strcpy(char* dst, const char* src) {
    char* d = dst;
    while ((*d++ = *src++)) {
    }
    return dst;
}

static void reverse(char* s) {
    size_t n = my_strlen(s);
    for (size_t i = 0; i < n / 2; i++) {
        char t = s[i];
        s[i] = s[n - 1 - i];
        s[n - 1 - i] = t;
    }
}

static int sign(int x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

struct __attribute__((packed)) record {
    uint8_t kind;
    uint32_t value; /* at offset 1: misaligned */
    uint16_t half;  /* at offset 5: misaligned */
    uint8_t tail;
};

static uint32_t load_word_asm(const void* p) {
    uint32_t v;
    __asm__ volatile("lw %0, 0(%1)" : "=r"(v) : "r"(p) : "memory");
    return v;
}

static void store_word_asm(void* p, uint32_t v) {
    __asm__ volatile("sw %0, 0(%1)" ::"r"(v), "r"(p) : "memory");
}

static uint32_t load_half_asm(const void* p) {
    uint32_t v;
    __asm__ volatile("lhu %0, 0(%1)" : "=r"(v) : "r"(p) : "memory");
    return v;
}

static void strings(void) {
    static const char* const words[] = {
        "", "a", "gap8", "fabric controller", "RISC-V RV32IMC", "0123456789abcdefg"};
    for (unsigned i = 0; i < sizeof words / sizeof words[0]; i++) {
        printf("\"%s\": strlen %u word_strlen %u runtime %u\n", words[i], (unsigned)my_strlen(words[i]),
               (unsigned)word_strlen(words[i]), (unsigned)strlen(words[i]));
    }
    static const char* const pairs[][2] = {{"abc", "abc"}, {"abc", "abd"}, {"abd", "abc"},  {"ab", "abc"},
                                           {"", "x"},      {"\xff", "a"},  {"same", "same"}};
    for (unsigned i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        printf("strcmp(\"%s\", \"%s\") sign %d\n", pairs[i][0][0] == '\xff' ? "\\xff" : pairs[i][0],
               pairs[i][1], sign(my_strcmp(pairs[i][0], pairs[i][1])));
    }
    char buf[64];
    my_strcpy(buf, "Hello, GAP8!");
    reverse(buf);
    printf("reversed: %s\n", buf);
}

static void memory(void) {
    uint8_t src[67], a[80], b[80];
    for (int i = 0; i < 67; i++)
        src[i] = (uint8_t)(i * 37 + 11);
    int mismatches = 0;
    /* Every source/destination alignment and a few lengths. */
    for (int so = 0; so < 4; so++) {
        for (int dof = 0; dof < 4; dof++) {
            for (int n = 0; n <= 63; n += 9) {
                memset(a, 0xEE, sizeof a);
                memset(b, 0xEE, sizeof b);
                my_memcpy(a + dof, src + so, (size_t)n);
                memcpy(b + dof, src + so, (size_t)n);
                if (memcmp(a, b, sizeof a) != 0) mismatches++;
            }
        }
    }
    printf("memcpy alignments: %d mismatches\n", mismatches);

    uint8_t m[16];
    for (int i = 0; i < 16; i++)
        m[i] = (uint8_t)i;
    memmove(m + 3, m, 10); /* overlapping, forwards */
    printf("memmove up:");
    for (int i = 0; i < 16; i++)
        printf(" %u", m[i]);
    memmove(m, m + 5, 10); /* overlapping, backwards */
    printf("\nmemmove down:");
    for (int i = 0; i < 16; i++)
        printf(" %u", m[i]);
    memset(m + 1, 0xA5, 7);
    printf("\nmemset:");
    for (int i = 0; i < 16; i++)
        printf(" %02x", m[i]);
    printf("\n");
}

static void misaligned(void) {
    static struct record rec;
    rec.kind = 1;
    rec.value = 0x89ABCDEFu;
    rec.half = 0xBEEF;
    rec.tail = 0x77;
    const uint8_t* raw = (const uint8_t*)&rec;
    printf("packed record (%u bytes):", (unsigned)sizeof rec);
    for (unsigned i = 0; i < sizeof rec; i++)
        printf(" %02x", raw[i]);
    printf("\n");
    printf("fields: kind %u value %08x half %04x tail %02x\n", rec.kind, rec.value, rec.half, rec.tail);

    static uint8_t buf[16] __attribute__((aligned(4)));
    for (int i = 0; i < 16; i++)
        buf[i] = (uint8_t)(0x10 + i);
    for (int off = 0; off < 4; off++)
        printf("lw at +%d: %08x, lhu at +%d: %04x\n", off, load_word_asm(buf + off), off + 1,
               load_half_asm(buf + off + 1));
    store_word_asm(buf + 3, 0xA1B2C3D4u);
    printf("after sw at +3:");
    for (int i = 0; i < 8; i++)
        printf(" %02x", buf[i]);
    printf("\n");
    uint32_t via_memcpy;
    memcpy(&via_memcpy, buf + 2, 4);
    printf("memcpy from +2: %08x\n", via_memcpy);
}

int main(void) {
    strings();
    memory();
    misaligned();
    return 0;
}
