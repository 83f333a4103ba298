/* Halts the HTIF way with exit code EXIT_CODE (a -D of the build): tohost = (EXIT_CODE << 1) | 1. */
    .section .text.init, "ax", @progbits
    .globl _start
_start:
    li      t2, (EXIT_CODE << 1) | 1
    la      t0, tohost
    sw      t2, 0(t0)
1:  j       1b

    .section .tohost, "aw", @progbits
    .p2align 6
    .globl tohost
tohost:
    .dword 0
    .globl fromhost
fromhost:
    .dword 0
