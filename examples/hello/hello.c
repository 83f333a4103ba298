/* Hello from the GAP8 fabric controller: who am I, a little arithmetic, and
 * the cycles and instructions a loop takes, read from the RI5CY performance
 * counters and from the standard mcycle/minstret. */
#include <gap8/core.h>
#include <gap8/memory_map.h>
#include <gap8/perf.h>
#include <gap8/runtime.h>

#include <stdint.h>

static uint32_t sum_of_squares(uint32_t n) {
    uint32_t sum = 0;
    for (uint32_t i = 1; i <= n; i++)
        sum += i * i;
    return sum;
}

int main(void) {
    printf("Hello from the GAP8 fabric controller!\n");
    printf("mhartid 0x%03x: cluster %u, core %u (the FC is cluster %u, core %u)\n", (unsigned)gap8_mhartid(),
           (unsigned)gap8_cluster_id(), (unsigned)gap8_core_id(), GAP8_FC_CLUSTER_ID, GAP8_FC_CORE_ID);
    printf("L2 at 0x%08x (%u KiB), FC TCDM at 0x%08x (%u KiB), FC clock %u MHz\n", GAP8_L2_BASE,
           GAP8_L2_SIZE / 1024, GAP8_FC_TCDM_BASE, GAP8_FC_TCDM_SIZE / 1024, GAP8_FC_FREQ_HZ / 1000000);

    for (uint32_t n = 10; n <= 1000; n *= 10)
        printf("sum of i*i for i = 1..%u = %u\n", n, sum_of_squares(n));

    gap8_perf_enable(1u << GAP8_PERF_CYCLES | 1u << GAP8_PERF_INSTR | 1u << GAP8_PERF_LD |
                     1u << GAP8_PERF_ST);
    gap8_perf_reset();
    uint32_t mcycle0 = gap8_mcycle(), minstret0 = gap8_minstret();

    volatile uint32_t acc = 0; /* volatile: one load and one store per iteration */
    for (uint32_t i = 0; i < 100; i++)
        acc += i;

    uint32_t mcycle1 = gap8_mcycle(), minstret1 = gap8_minstret();
    gap8_perf_stop();
    uint32_t cycles = gap8_perf_read(GAP8_PERF_CYCLES), instrs = gap8_perf_read(GAP8_PERF_INSTR);
    printf("loop of 100 iterations: acc = %u\n", (unsigned)acc);
    printf("  perf counters: %u cycles, %u instructions, %u loads, %u stores\n", (unsigned)cycles,
           (unsigned)instrs, (unsigned)gap8_perf_read(GAP8_PERF_LD), (unsigned)gap8_perf_read(GAP8_PERF_ST));
    printf("  mcycle/minstret: %u cycles, %u instructions\n", (unsigned)(mcycle1 - mcycle0),
           (unsigned)(minstret1 - minstret0));
    if (instrs) printf("  CPI %u.%02u\n", cycles / instrs, cycles % instrs * 100 / instrs);
    printf("Bye.\n");
    return 0;
}
