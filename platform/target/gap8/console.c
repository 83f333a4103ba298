/* gap8 backend: console output through the virtual stdout device and exit
 * through the SoC control CORESTATUS register (gap8.md A3; offsets in regs.h). */
#include <gap8/memory_map.h>
#include <gap8/regs.h>
#include <gap8/runtime.h>

#include <stdint.h>

/* Each core has its own PUTC register, so lines printed by different cores stay whole: crt0.S
 * puts this core's PUTC address in tp (no TLS here), computed once from mhartid. */
static inline volatile uint32_t* putc_register(void) {
    volatile uint32_t* reg;
    __asm__("mv %0, tp" : "=r"(reg));
    return reg;
}

#define SOC_CTRL_CORESTATUS (*(volatile uint32_t*)(GAP8_SOC_CTRL_BASE + GAP8_SOC_CTRL_CORESTATUS_OFFSET))

int putchar(int c) {
    *putc_register() = (unsigned char)c;
    return (unsigned char)c;
}

void exit(int code) {
    SOC_CTRL_CORESTATUS =
        GAP8_SOC_CTRL_CORESTATUS_EOC_BIT | ((uint32_t)code & ~GAP8_SOC_CTRL_CORESTATUS_EOC_BIT);
    /* A simulator stops at the write; real hardware may take a while, so wait. */
    for (;;)
        __asm__ volatile("wfi");
}
