/* gap8 backend: console output through the virtual stdout device and exit
 * through the SoC control CORESTATUS register (gap8.md A3; offsets in regs.h). */
#include <gap8/memory_map.h>
#include <gap8/regs.h>
#include <gap8/runtime.h>

#include <stdint.h>

/* The FC's own PUTC register: one per (cluster, core), so output of different cores stays apart. */
#define FC_PUTC                                                                                              \
    (*(volatile uint32_t*)(GAP8_STDOUT_BASE + GAP8_STDOUT_PUTC_OFFSET(GAP8_FC_CLUSTER_ID, GAP8_FC_CORE_ID)))

#define SOC_CTRL_CORESTATUS (*(volatile uint32_t*)(GAP8_SOC_CTRL_BASE + GAP8_SOC_CTRL_CORESTATUS_OFFSET))

int putchar(int c) {
    FC_PUTC = (unsigned char)c;
    return (unsigned char)c;
}

void exit(int code) {
    SOC_CTRL_CORESTATUS =
        GAP8_SOC_CTRL_CORESTATUS_EOC_BIT | ((uint32_t)code & ~GAP8_SOC_CTRL_CORESTATUS_EOC_BIT);
    /* A simulator stops at the write; real hardware may take a while, so wait. */
    for (;;)
        __asm__ volatile("wfi");
}
