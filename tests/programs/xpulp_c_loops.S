/* Hardware loops written in assembly with the <gap8/hwloop.h> macros, called from xpulp_c.c.
 * Xpulp instructions in the bodies are .insn lines (clang's assembler does not know them):
 *   p.lw rD, 4(rs1!)     .insn i 0x0b, 2, rD, 4(rs1)
 *   p.sw rs2, 4(rs1!)    .insn s 0x2b, 2, rs2, 4(rs1)
 *   p.max rD, rs1, rs2   .insn r 0x33, 6, 0x02, rD, rs1, rs2 */
#include <gap8/hwloop.h>

    .text
    .option norvc

/* int32_t hwloop_sum(const int32_t *p, uint32_t n): p[0] + ... + p[n-1] (lp.setup, count in a1). */
    .globl hwloop_sum
    .type hwloop_sum, @function
hwloop_sum:
    li a2, 0
    beqz a1, 1f                   /* a hardware loop runs its body at least once */
    GAP8_HWLOOP_BEGIN 0, a1
    .insn i 0x0b, 2, t0, 4(a0)    /* p.lw t0, 4(a0!) */
    add a2, a2, t0
    GAP8_HWLOOP_END 0
1:  mv a0, a2
    ret
    .size hwloop_sum, . - hwloop_sum

/* int32_t hwloop_row_max(const int32_t *p, uint32_t rows, uint32_t cols, int32_t *max):
 * max[r] = the largest of row r (cols words); returns the sum of the max[r]. Nested loops (outer
 * loop 1, inner loop 0) with instructions before and after the inner loop. rows, cols >= 1. */
    .globl hwloop_row_max
    .type hwloop_row_max, @function
hwloop_row_max:
    li a4, 0
    GAP8_HWLOOP_BEGIN 1, a1
    lui t1, 0x80000               /* INT32_MIN */
    GAP8_HWLOOP_BEGIN 0, a2
    .insn i 0x0b, 2, t0, 4(a0)    /* p.lw t0, 4(a0!) */
    .insn r 0x33, 6, 0x02, t1, t1, t0 /* p.max t1, t1, t0 */
    GAP8_HWLOOP_END 0
    add a4, a4, t1
    .insn s 0x2b, 2, t1, 4(a3)    /* p.sw t1, 4(a3!) */
    GAP8_HWLOOP_END 1
    mv a0, a4
    ret
    .size hwloop_row_max, . - hwloop_row_max

/* int32_t hwloopi_sum8(const int32_t *p): p[0] + ... + p[7] (lp.setupi, count 8). */
    .globl hwloopi_sum8
    .type hwloopi_sum8, @function
hwloopi_sum8:
    li a2, 0
    GAP8_HWLOOPI_BEGIN 0, 8
    .insn i 0x0b, 2, t0, 4(a0)    /* p.lw t0, 4(a0!) */
    add a2, a2, t0
    GAP8_HWLOOP_END 0
    mv a0, a2
    ret
    .size hwloopi_sum8, . - hwloopi_sum8

/* int32_t hwloop_sum_split(const int32_t *p, uint32_t n): as hwloop_sum with the three-instruction
 * setup lp.starti / lp.endi / lp.count, then 5 more words with lp.counti (same start and end). n >= 1. */
    .globl hwloop_sum_split
    .type hwloop_sum_split, @function
hwloop_sum_split:
    li a2, 0
    GAP8_LP_STARTI 1, 2f
    GAP8_LP_ENDI 1, 3f
    GAP8_LP_COUNT 1, a1
2:  .insn i 0x0b, 2, t0, 4(a0)    /* p.lw t0, 4(a0!) */
3:  add a2, a2, t0
    GAP8_LP_STARTI 1, 4f
    GAP8_LP_ENDI 1, 5f
    GAP8_LP_COUNTI 1, 5
4:  .insn i 0x0b, 2, t0, 4(a0)    /* p.lw t0, 4(a0!) */
5:  add a2, a2, t0
    mv a0, a2
    ret
    .size hwloop_sum_split, . - hwloop_sum_split
