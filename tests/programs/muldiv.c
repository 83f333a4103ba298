/* The M extension on edge operands, through inline asm so that the compiler
 * cannot fold anything: mul, mulh, mulhsu, mulhu, div, divu, rem, remu for every
 * pair of a set of operands that includes 0, 1, -1, INT_MIN and INT_MAX, then the
 * cases the spec defines specially (division by zero, INT_MIN / -1) checked. */
#include <gap8/runtime.h>

#include <stdint.h>

#include "asm_ops.h"

DEFINE_RR_OP(mul)
DEFINE_RR_OP(mulh)
DEFINE_RR_OP(mulhsu)
DEFINE_RR_OP(mulhu)
DEFINE_RR_OP(div)
DEFINE_RR_OP(divu)
DEFINE_RR_OP(rem)
DEFINE_RR_OP(remu)

typedef uint32_t (*rr_op)(uint32_t, uint32_t);
static const struct {
    const char* name;
    rr_op fn;
} ops[] = {
    {"mul", op_mul}, {"mulh", op_mulh}, {"mulhsu", op_mulhsu}, {"mulhu", op_mulhu},
    {"div", op_div}, {"divu", op_divu}, {"rem", op_rem},       {"remu", op_remu},
};
#define N_OPS (sizeof ops / sizeof ops[0])

static const uint32_t operands[] = {
    0,
    1,
    0xFFFFFFFFu /* -1 */,
    2,
    0x80000000u /* INT_MIN */,
    0x7FFFFFFFu /* INT_MAX */,
    7,
    0xFFFFFFF9u /* -7 */,
    0x12345678u,
    0xDEADBEEFu,
};
#define N_OPERANDS (sizeof operands / sizeof operands[0])

static int failures;
static void expect(const char* what, uint32_t got, uint32_t want) {
    printf("%-28s = 0x%08x %s\n", what, got, got == want ? "ok" : "WRONG");
    if (got != want) failures++;
}

/* 64-bit / and % in C: the compiler calls the runtime's __udivdi3 & co. (volatile: no folding). */
static void int64_division(void) {
    static volatile uint64_t un[] = {0x123456789ABCDEF0ull, 0xFFFFFFFFFFFFFFFFull, 1000000007ull,
                                     0x8000000000000000ull};
    static volatile uint64_t ud[] = {12345ull, 0x100000000ull, 0xFFFFFFFFFFFFFFFFull, 0x8000000000000001ull,
                                     3ull};
    for (unsigned i = 0; i < 4; i++) {
        for (unsigned j = 0; j < 5; j++) {
            uint64_t n = un[i], d = ud[j];
            printf("u64 %llx / %llx = %llx rem %llx\n", n, d, n / d, n % d);
        }
    }
    static volatile int64_t sn[] = {-1000000000000ll, 1000000000000ll, -7, (int64_t)0x8000000000000000ull};
    static volatile int64_t sd[] = {7, -7, 1000003, -1};
    for (unsigned i = 0; i < 4; i++) {
        for (unsigned j = 0; j < 4; j++) {
            int64_t n = sn[i], d = sd[j];
            if (d == -1 && n == (int64_t)0x8000000000000000ull) continue; /* overflow: undefined in C */
            printf("s64 %lld / %lld = %lld rem %lld\n", n, d, n / d, n % d);
        }
    }
}

int main(void) {
    uint32_t digest = 0;
    for (unsigned i = 0; i < N_OPERANDS; i++) {
        for (unsigned j = 0; j < N_OPERANDS; j++) {
            uint32_t a = operands[i], b = operands[j];
            printf("%08x %08x:", a, b);
            for (unsigned k = 0; k < N_OPS; k++) {
                uint32_t r = ops[k].fn(a, b);
                digest = (digest ^ r) * 0x01000193u; /* FNV-1a style */
                printf(" %08x", r);
            }
            printf("\n");
        }
    }
    printf("columns: ");
    for (unsigned k = 0; k < N_OPS; k++)
        printf("%s ", ops[k].name);
    printf("\ndigest 0x%08x\n", digest);

    expect("div 5 / 0", op_div(5, 0), 0xFFFFFFFFu);
    expect("divu 5 / 0", op_divu(5, 0), 0xFFFFFFFFu);
    expect("rem 5 % 0", op_rem(5, 0), 5);
    expect("remu 5 % 0", op_remu(5, 0), 5);
    expect("div INT_MIN / -1", op_div(0x80000000u, 0xFFFFFFFFu), 0x80000000u);
    expect("rem INT_MIN % -1", op_rem(0x80000000u, 0xFFFFFFFFu), 0);
    expect("div -7 / 2", op_div(0xFFFFFFF9u, 2), 0xFFFFFFFDu);
    expect("rem -7 % 2", op_rem(0xFFFFFFF9u, 2), 0xFFFFFFFFu);
    expect("mulh -1 * -1", op_mulh(0xFFFFFFFFu, 0xFFFFFFFFu), 0);
    expect("mulhu -1 * -1", op_mulhu(0xFFFFFFFFu, 0xFFFFFFFFu), 0xFFFFFFFEu);
    expect("mulhsu -1 * 0xFFFFFFFF", op_mulhsu(0xFFFFFFFFu, 0xFFFFFFFFu), 0xFFFFFFFFu);
    expect("mulh INT_MIN * INT_MIN", op_mulh(0x80000000u, 0x80000000u), 0x40000000u);

    /* Destination equal to both sources. */
    uint32_t x = 0x10001;
    __asm__ volatile("mul %0, %0, %0" : "+r"(x));
    expect("mul x, x, x (x = 0x10001)", x, 0x00020001u);
    x = 100;
    __asm__ volatile("divu %0, %0, %0" : "+r"(x));
    expect("divu x, x, x (x = 100)", x, 1);
    int64_division();
    printf("%d failures\n", failures);
    return failures;
}
