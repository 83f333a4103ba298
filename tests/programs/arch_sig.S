/* A program in the style of the RISC-V architecture tests: no runtime, its own
 * _start; results are stored between begin_signature and end_signature (a
 * .data block aligned to 16 bytes, one 32-bit word per result), then checked
 * against the expected words, and the program halts the HTIF way by writing to
 * `tohost`: 1 means exit code 0; (n << 1) | 1 means exit code n, here the
 * 1-based index of the first wrong word. */

#define RESULT(idx, reg) sw reg, (idx * 4)(s0)

    .section .text.init, "ax", @progbits
    .globl _start
_start:
    la      s0, begin_signature

    li      a0, 0x7fffffff
    li      a1, 1
    add     t0, a0, a1
    RESULT(0, t0)               /* add overflow: 0x80000000 */
    sub     t0, zero, a1
    RESULT(1, t0)               /* 0 - 1: 0xffffffff */
    li      a2, 31
    sll     t0, a1, a2
    RESULT(2, t0)               /* 1 << 31 */
    li      a2, 33
    sll     t0, a1, a2
    RESULT(3, t0)               /* 1 << (33 & 31) = 2 */
    li      a3, 0x80000000
    li      a2, 31
    srl     t0, a3, a2
    RESULT(4, t0)               /* 1 */
    sra     t0, a3, a2
    RESULT(5, t0)               /* 0xffffffff */
    srai    t0, a3, 4
    RESULT(6, t0)               /* 0xf8000000 */
    li      a4, 0xff00ff00
    li      a5, 0x0ff00ff0
    xor     t0, a4, a5
    RESULT(7, t0)               /* 0xf0f0f0f0 */
    and     t0, a4, a5
    RESULT(8, t0)               /* 0x0f000f00 */
    li      a6, -1
    slt     t0, a6, a1
    RESULT(9, t0)               /* -1 < 1 signed: 1 */
    sltu    t0, a6, a1
    RESULT(10, t0)              /* 0xffffffff < 1 unsigned: 0 */
    li      a4, 0x12345678
    li      a5, 0x9abcdef0
    mul     t0, a4, a5
    RESULT(11, t0)              /* 0x242d2080 */
    mulh    t0, a4, a5
    RESULT(12, t0)              /* 0xf8cc93d6 */
    mulhu   t0, a4, a5
    RESULT(13, t0)              /* 0x0b00ea4e */
    li      a4, -100
    li      a5, 7
    div     t0, a4, a5
    RESULT(14, t0)              /* -14: 0xfffffff2 */
    rem     t0, a4, a5
    RESULT(15, t0)              /* -2: 0xfffffffe */
    li      a4, 0xffffffff
    li      a5, 16
    divu    t0, a4, a5
    RESULT(16, t0)              /* 0x0fffffff */
    li      a4, 5
    div     t0, a4, zero
    RESULT(17, t0)              /* division by zero: 0xffffffff */
    lui     t0, 0xabcde
    RESULT(18, t0)              /* 0xabcde000 */
1:  jal     t0, 2f
2:  la      t1, 1b
    sub     t0, t0, t1
    RESULT(19, t0)              /* jal link = its own pc + 4: 4 */
    li      t0, 0
    blt     a6, a1, 3f          /* -1 < 1: taken */
    addi    t0, t0, 1
3:  bltu    a6, a1, 4f          /* 0xffffffff < 1: not taken */
    addi    t0, t0, 2
4:  bge     a1, a6, 5f          /* 1 >= -1: taken */
    addi    t0, t0, 4
5:  bgeu    a1, a6, 6f          /* 1 >= 0xffffffff: not taken */
    addi    t0, t0, 8
6:  RESULT(20, t0)              /* 2 + 8 = 10 */
    li      a4, 0x1234abcd
    sw      a4, 84(s0)
    lh      t0, 84(s0)
    RESULT(22, t0)              /* lh of 0xabcd: 0xffffabcd */
    lbu     t0, 87(s0)
    RESULT(23, t0)              /* lbu of the top byte: 0x12 (word 21 stays 0x1234abcd) */

    /* Compare with the expected words; t2 = 1-based index of the first mismatch. */
    la      a0, begin_signature
    la      a1, expected
    la      a2, end_signature
    li      t2, 1
7:  bgeu    a0, a2, 9f
    lw      t0, 0(a0)
    lw      t1, 0(a1)
    bne     t0, t1, 8f
    addi    a0, a0, 4
    addi    a1, a1, 4
    addi    t2, t2, 1
    j       7b
8:  slli    t2, t2, 1           /* fail: tohost = (index << 1) | 1 */
    ori     t2, t2, 1
    j       10f
9:  li      t2, 1               /* pass: tohost = 1 */
10: la      t0, tohost
    sw      t2, 0(t0)
11: j       11b

    .section .rodata
    .p2align 2
expected:
    .word 0x80000000, 0xffffffff, 0x80000000, 0x00000002
    .word 0x00000001, 0xffffffff, 0xf8000000, 0xf0f0f0f0
    .word 0x0f000f00, 0x00000001, 0x00000000, 0x242d2080
    .word 0xf8cc93d6, 0x0b00ea4e, 0xfffffff2, 0xfffffffe
    .word 0x0fffffff, 0xffffffff, 0xabcde000, 0x00000004
    .word 0x0000000a, 0x1234abcd, 0xffffabcd, 0x00000012

    .data
    .p2align 4
    .globl begin_signature
begin_signature:
    .fill 24, 4, 0xdeadbeef
    .globl end_signature
end_signature:

    .section .tohost, "aw", @progbits
    .p2align 6
    .globl tohost
tohost:
    .dword 0
    .globl fromhost
fromhost:
    .dword 0
