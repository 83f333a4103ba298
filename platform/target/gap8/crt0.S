/* gap8 start-up for the fabric controller: the simulator (or the ROM boot
 * loader) jumps to _start with undefined registers. Set gp and sp, clear
 * .sbss/.bss, run main(0, 0) and pass its result to exit(). */
#include <gap8/memory_map.h>

    .section .text.start, "ax", @progbits
    .globl _start
    .type _start, @function
_start:
    .option push
    .option norelax
    la      gp, __global_pointer$
    .option pop
    la      sp, _stack_top
    call    __gap8_set_putc_tp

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

/* Where the cluster cores start (the FC writes this address to BOOTADDR): set gp, give
 * each core its stack at the top of L1 (core i: _cl_stack_tops + (i + 1) * _cl_stack_size, see
 * link.ld.in) and enter the cluster runtime with the core id. */
    .section .text.cluster_start, "ax", @progbits
    .globl _cluster_start
    .type _cluster_start, @function
    .p2align 2
_cluster_start:
    .option push
    .option norelax
    la      gp, __global_pointer$
    .option pop
    csrr    a0, mhartid
    andi    a0, a0, 0xf
    la      t0, _cl_stack_size
    addi    t1, a0, 1
    mul     t1, t1, t0
    la      sp, _cl_stack_tops
    add     sp, sp, t1
    mv      s0, a0
    call    __gap8_set_putc_tp
    mv      a0, s0
    call    __gap8_cluster_entry
1:  j       1b
    .size _cluster_start, . - _cluster_start

/* tp = this core's PUTC register of the virtual stdout: base + cluster_id[5:0] << 7 |
 * core_id[3:0] << 3 (regs.h), cluster and core id from mhartid. Clobbers t0, t1. */
    .section .text.start, "ax", @progbits
    .globl __gap8_set_putc_tp
    .type __gap8_set_putc_tp, @function
__gap8_set_putc_tp:
    csrr    t0, mhartid
    srli    t1, t0, 5
    andi    t1, t1, 0x3f
    slli    t1, t1, 7
    andi    t0, t0, 0xf
    slli    t0, t0, 3
    or      t0, t0, t1
    li      tp, GAP8_STDOUT_BASE
    add     tp, tp, t0
    ret
    .size __gap8_set_putc_tp, . - __gap8_set_putc_tp
