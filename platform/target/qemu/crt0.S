/* qemu start-up (Linux user mode): the kernel has set sp (argc, argv, envp
 * on the stack) and zeroed .bss. Run main(argc, argv) and exit with its result. */
    .section .text.start, "ax", @progbits
    .globl _start
    .type _start, @function
_start:
    lw      a0, 0(sp)
    addi    a1, sp, 4
    call    main
    call    exit
1:  j       1b
    .size _start, . - _start
