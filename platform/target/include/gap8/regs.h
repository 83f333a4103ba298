/* Register offsets of the GAP8 peripherals that gap8sim models, shared by the
 * simulator's device models (C++) and the target runtime (C). The base
 * addresses are in the generated <gap8/memory_map.h> (from configs/gap8.yaml).
 * Sources: ../shared/specs/gap8.md A3/A4 and GVSoC's device models. */
#ifndef GAP8_REGS_H
#define GAP8_REGS_H

/* Virtual stdout (GVSoC stdout): one 32-bit PUTC register per core; a write
 * prints its low byte. Offset = cluster_id[5:0] << 7 | core_id[3:0] << 3. */
#define GAP8_STDOUT_PUTC_OFFSET(cluster_id, core_id) ((((cluster_id)&0x3f) << 7) | (((core_id)&0xf) << 3))

/* APB SoC control: CORESTATUS. Writing (1 << 31) | code ends the run with exit code `code`. */
#define GAP8_SOC_CTRL_CORESTATUS_OFFSET 0xA0
#define GAP8_SOC_CTRL_CORESTATUS_EOC_BIT 0x80000000u

/* GPIO: direction (1 = output), input level, output level; one bit per pad. */
#define GAP8_GPIO_PADDIR_OFFSET 0x00
#define GAP8_GPIO_PADIN_OFFSET 0x04
#define GAP8_GPIO_PADOUT_OFFSET 0x08

/* FC timer (timer unit v2, 64-bit mode not modelled): CFG_LO bit 0 enables
 * counting, bit 1 resets the counter; CNT_LO/CNT_HI count FC clock cycles. */
#define GAP8_TIMER_CFG_LO_OFFSET 0x00
#define GAP8_TIMER_CFG_HI_OFFSET 0x04
#define GAP8_TIMER_CNT_LO_OFFSET 0x08
#define GAP8_TIMER_CNT_HI_OFFSET 0x0C
#define GAP8_TIMER_CFG_ENABLE_BIT 0x1u
#define GAP8_TIMER_CFG_RESET_BIT 0x2u

/* RI5CY performance counters (gap8.md F). */
#define GAP8_CSR_PCCR0 0x780
#define GAP8_CSR_PCCR_ALL 0x79F
#define GAP8_CSR_PCER 0x7A0
#define GAP8_CSR_PCMR 0x7A1
#define GAP8_PCMR_ACTIVE 0x1u
#define GAP8_PCMR_SATURATE 0x2u

/* Performance-counter event numbers (gap8.md F). */
#define GAP8_PERF_CYCLES 0
#define GAP8_PERF_INSTR 1
#define GAP8_PERF_LD_STALL 2
#define GAP8_PERF_JR_STALL 3
#define GAP8_PERF_IMISS 4
#define GAP8_PERF_LD 5
#define GAP8_PERF_ST 6
#define GAP8_PERF_JUMP 7
#define GAP8_PERF_BRANCH 8
#define GAP8_PERF_BTAKEN 9
#define GAP8_PERF_RVC 10
#define GAP8_PERF_ELW 11
#define GAP8_PERF_LD_EXT 12
#define GAP8_PERF_ST_EXT 13
#define GAP8_PERF_LD_EXT_CYC 14
#define GAP8_PERF_ST_EXT_CYC 15
#define GAP8_PERF_TCDM_CONT 16

#endif
