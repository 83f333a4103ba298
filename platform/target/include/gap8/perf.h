/* RI5CY performance counters (gap8.md F) and the standard mcycle/minstret.
 * Typical use: gap8_perf_enable(1 << GAP8_PERF_CYCLES | 1 << GAP8_PERF_INSTR);
 * gap8_perf_reset(); ... gap8_perf_read(GAP8_PERF_INSTR). */
#ifndef GAP8_PERF_H
#define GAP8_PERF_H

#include <stdint.h>

#include <gap8/regs.h>

#define GAP8_CSR_STR_(x) #x
#define GAP8_CSR_STR(x) GAP8_CSR_STR_(x)

/// Selects the counted events (PCER: bit n enables event n) and starts counting.
static inline void gap8_perf_enable(uint32_t event_mask) {
    __asm__ volatile("csrw " GAP8_CSR_STR(GAP8_CSR_PCER) ", %0" ::"r"(event_mask));
    __asm__ volatile("csrw " GAP8_CSR_STR(GAP8_CSR_PCMR) ", %0" ::"r"(GAP8_PCMR_ACTIVE));
}

/// Stops counting (the counters keep their values).
static inline void gap8_perf_stop(void) { __asm__ volatile("csrw " GAP8_CSR_STR(GAP8_CSR_PCMR) ", zero"); }

/// Writes 0 to every counter (through PCCR31, which writes all of them).
static inline void gap8_perf_reset(void) {
    __asm__ volatile("csrw " GAP8_CSR_STR(GAP8_CSR_PCCR_ALL) ", zero");
}

/* csrr needs the CSR number as an immediate, hence one case per counter. */
#define GAP8_PERF_READ_CASE(n)                                                                               \
    case n: __asm__ volatile("csrr %0, " GAP8_CSR_STR(GAP8_CSR_PCCR0) " + " #n : "=r"(v)); break;

/// Reads counter `event` (PCCR0 + event, event = GAP8_PERF_*); 0 for an unknown event.
static inline uint32_t gap8_perf_read(int event) {
    uint32_t v = 0;
    switch (event) {
        GAP8_PERF_READ_CASE(0)
        GAP8_PERF_READ_CASE(1)
        GAP8_PERF_READ_CASE(2)
        GAP8_PERF_READ_CASE(3)
        GAP8_PERF_READ_CASE(4)
        GAP8_PERF_READ_CASE(5)
        GAP8_PERF_READ_CASE(6)
        GAP8_PERF_READ_CASE(7)
        GAP8_PERF_READ_CASE(8)
        GAP8_PERF_READ_CASE(9)
        GAP8_PERF_READ_CASE(10)
        GAP8_PERF_READ_CASE(11)
        GAP8_PERF_READ_CASE(12)
        GAP8_PERF_READ_CASE(13)
        GAP8_PERF_READ_CASE(14)
        GAP8_PERF_READ_CASE(15)
        GAP8_PERF_READ_CASE(16)
    default: break;
    }
    return v;
}

/// Standard machine cycle counter (mcycle, CSR 0xB00), low 32 bits.
static inline uint32_t gap8_mcycle(void) {
    uint32_t v;
    __asm__ volatile("csrr %0, 0xB00" : "=r"(v));
    return v;
}

/// Standard retired-instruction counter (minstret, CSR 0xB02), low 32 bits.
static inline uint32_t gap8_minstret(void) {
    uint32_t v;
    __asm__ volatile("csrr %0, 0xB02" : "=r"(v));
    return v;
}

/// 64-bit mcycle (mcycleh 0xB80 : mcycle), read so that a carry between the halves is not missed.
static inline uint64_t gap8_mcycle64(void) {
    uint32_t hi, lo, hi2;
    do {
        __asm__ volatile("csrr %0, 0xB80" : "=r"(hi));
        __asm__ volatile("csrr %0, 0xB00" : "=r"(lo));
        __asm__ volatile("csrr %0, 0xB80" : "=r"(hi2));
    } while (hi != hi2);
    return (uint64_t)hi << 32 | lo;
}

#endif
