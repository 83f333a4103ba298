/* The matmul inner kernel: 2 rows of A times every column of B (given as rows of Bt),
 * 2 x 2 outputs at a time, 4 MACs per instruction with GAP8's packed dot products.
 *
 *   void mm_2rows_usp(const uint8_t* a, const int8_t* bt, int32_t* c, uint32_t k, uint32_t n);
 *   void mm_2rows_sp (const int8_t* a,  const int8_t* bt, int32_t* c, uint32_t k, uint32_t n);
 *
 * a: rows 0 and 1 of A (row 1 at a + k); bt: n columns of k bytes; c: rows 0 and 1 of C (row 1 at
 * c + 4n). k is a multiple of 4 (>= 4), n is even (>= 2). _usp uses pv.sdotusp.b (unsigned
 * activations x signed weights), _sp pv.sdotsp.b (both signed).
 *
 * Two nested hardware loops (clang cannot make them): loop 1 over the n/2 column pairs, loop 0
 * over the k/4 words, whose body is 4 post-increment loads (p.lw) and 4 dot products, so 16 MACs
 * per 8 cycles, with no load-use stall (each loaded word is used two instructions later or more). */
#include <gap8/hwloop.h>

.macro MM_2ROWS name, funct7
    .text
    .globl \name
    .type \name, @function
    .p2align 2
\name:
    addi    sp, sp, -32
    sw      s0, 28(sp)
    sw      s1, 24(sp)
    sw      s2, 20(sp)
    sw      s3, 16(sp)
    sw      s4, 12(sp)
    add     t6, a0, a3              /* A row 1 */
    srli    t5, a3, 2               /* k / 4 words per dot product */
    srli    t4, a4, 1               /* n / 2 column pairs */
    slli    a4, a4, 2
    add     a4, a2, a4              /* C row 1 */
    .option push
    .option norvc                   /* hardware-loop bodies: 32-bit instructions only */
    GAP8_LP_SETUP 1, t4, 2f
    mv      t0, a0                  /* A row 0, row 1 */
    mv      t1, t6
    mv      t2, a1                  /* B columns j, j + 1 */
    add     t3, a1, a3
    li      a5, 0                   /* the 4 accumulators: c00 c01 c10 c11 */
    li      a6, 0
    li      a7, 0
    li      s0, 0
    GAP8_LP_SETUP 0, t5, 1f
    .insn i 0x0b, 2, s1, t0, 4      /* p.lw s1, 4(t0!) */
    .insn i 0x0b, 2, s2, t1, 4      /* p.lw s2, 4(t1!) */
    .insn i 0x0b, 2, s3, t2, 4      /* p.lw s3, 4(t2!) */
    .insn i 0x0b, 2, s4, t3, 4      /* p.lw s4, 4(t3!) */
    .insn r 0x57, 1, \funct7, a5, s1, s3
    .insn r 0x57, 1, \funct7, a6, s1, s4
    .insn r 0x57, 1, \funct7, a7, s2, s3
1:  .insn r 0x57, 1, \funct7, s0, s2, s4   /* last of loop 0 */
    .insn s 0x2b, 2, a5, 4(a2)      /* p.sw a5, 4(a2!) */
    .insn s 0x2b, 2, a6, 4(a2)
    .insn s 0x2b, 2, a7, 4(a4)      /* p.sw a7, 4(a4!) */
    .insn s 0x2b, 2, s0, 4(a4)
    add     a1, a1, a3              /* next column pair: bt += 2k */
2:  add     a1, a1, a3              /* last of loop 1 */
    .option pop
    lw      s0, 28(sp)
    lw      s1, 24(sp)
    lw      s2, 20(sp)
    lw      s3, 16(sp)
    lw      s4, 12(sp)
    addi    sp, sp, 32
    ret
    .size \name, . - \name
.endm

    MM_2ROWS mm_2rows_usp, 0x54     /* pv.sdotusp.b: funct6 101010 */
    MM_2ROWS mm_2rows_sp, 0x5c      /* pv.sdotsp.b: funct6 101110 */
