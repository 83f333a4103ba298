/* gap8 start-up for the fabric controller: the simulator (or the ROM boot
 * loader) jumps to _start with undefined registers. Set gp and sp, clear
 * .sbss/.bss, run main(0, 0) and pass its result to exit(). */
    .section .text.start, "ax", @progbits
    .globl _start
    .type _start, @function
_start:
    .option push
    .option norelax
    la      gp, __global_pointer$
    .option pop
    la      sp, _stack_top

    /* The loader zero-fills p_memsz beyond p_filesz; a real boot does not. */
    la      a0, _bss_start
    la      a1, _bss_end
1:  bgeu    a0, a1, 2f
    sw      zero, 0(a0)
    addi    a0, a0, 4
    j       1b
2:
    li      a0, 0
    li      a1, 0
    call    main
    call    exit
3:  j       3b
    .size _start, . - _start
