/* Exact counter deltas around straight-line asm blocks, so a counter that
 * counts the wrong thing, or one too many or too few, shows. A CSR read returns
 * the count before the reading instruction retires, so the delta between two
 * reads is the first read plus the instructions between them:
 * 1 csrr + 100 addi = 101 instructions. Cycles depend on the timing model, so
 * only their lower bound is checked. */
#include <gap8/perf.h>
#include <gap8/runtime.h>

#include <stdint.h>

#define STR_(x) #x
#define STR(x) STR_(x)
#define PCCR(event) STR(GAP8_CSR_PCCR0) " + " STR(event)

/* Delta of CSR `csr` across `body` (one asm string, may use %2 = buf). */
#define DELTA(csr, body, buf)                                                                                \
    __extension__({                                                                                          \
        uint32_t before_, after_;                                                                            \
        __asm__ volatile("csrr %0, " csr "\n\t" body "\n\tcsrr %1, " csr                                     \
                         : "=&r"(before_), "=&r"(after_)                                                     \
                         : "r"(buf)                                                                          \
                         : "t0", "memory");                                                                  \
        after_ - before_;                                                                                    \
    })

#define ADDI_100 ".rept 100\n\taddi t0, t0, 1\n\t.endr"
#define LW_10 ".rept 10\n\tlw t0, 0(%2)\n\t.endr"
#define SW_10 ".rept 10\n\tsw zero, 4(%2)\n\t.endr"
/* 10 taken branches that skip an instruction, 10 not taken. */
#define BRANCHES_20 ".rept 10\n\tbeq zero, zero, 1f\n\taddi t0, t0, 1\n1:\n\tbne zero, zero, 2f\n2:\n\t.endr"
/* 10 taken branches whose target is the next instruction: still taken (the condition holds). */
#define BRANCHES_TO_NEXT_10 ".rept 10\n\tbeq zero, zero, 1f\n1:\n\t.endr"
#define RVC_10 ".option push\n\t.option rvc\n\t.rept 10\n\tc.addi t0, 1\n\t.endr\n\t.option pop"

static int failures;

static void expect(const char* what, uint32_t got, uint32_t want) {
    printf("%-42s %u %s\n", what, (unsigned)got, got == want ? "ok" : "WRONG");
    if (got != want) failures++;
}

int main(void) {
    uint32_t buf[4] = {1, 2, 3, 4};

    expect("minstret: csrr + 100 addi", DELTA("minstret", ADDI_100, buf), 101);
    uint32_t cycles = DELTA("mcycle", ADDI_100, buf);
    printf("%-42s %s\n", "mcycle: csrr + 100 addi >= 101 cycles", cycles >= 101 ? "ok" : "WRONG");
    if (cycles < 101) failures++;

    gap8_perf_enable(1u << GAP8_PERF_CYCLES | 1u << GAP8_PERF_INSTR | 1u << GAP8_PERF_LD |
                     1u << GAP8_PERF_ST | 1u << GAP8_PERF_BRANCH | 1u << GAP8_PERF_BTAKEN |
                     1u << GAP8_PERF_RVC);
    expect("PCCR instr: csrr + 100 addi", DELTA(PCCR(GAP8_PERF_INSTR), ADDI_100, buf), 101);
    expect("PCCR loads: 10 lw", DELTA(PCCR(GAP8_PERF_LD), LW_10, buf), 10);
    expect("PCCR stores: 10 sw", DELTA(PCCR(GAP8_PERF_ST), SW_10, buf), 10);
    expect("PCCR branches: 10 taken + 10 not taken", DELTA(PCCR(GAP8_PERF_BRANCH), BRANCHES_20, buf), 20);
    expect("PCCR taken branches: 10 taken", DELTA(PCCR(GAP8_PERF_BTAKEN), BRANCHES_20, buf), 10);
    expect("PCCR taken branches: 10 taken to pc + 4", DELTA(PCCR(GAP8_PERF_BTAKEN), BRANCHES_TO_NEXT_10, buf),
           10);
    expect("PCCR compressed: 10 c.addi", DELTA(PCCR(GAP8_PERF_RVC), RVC_10, buf), 10);
    cycles = DELTA(PCCR(GAP8_PERF_CYCLES), ADDI_100, buf);
    printf("%-42s %s\n", "PCCR cycles: csrr + 100 addi >= 101", cycles >= 101 ? "ok" : "WRONG");
    if (cycles < 101) failures++;

    /* Event not enabled in PCER: no counting. */
    gap8_perf_enable(1u << GAP8_PERF_CYCLES);
    expect("PCCR instr with the event disabled", DELTA(PCCR(GAP8_PERF_INSTR), ADDI_100, buf), 0);
    /* Counting stopped (PCMR = 0), then every counter reset through PCCR31. */
    gap8_perf_enable(1u << GAP8_PERF_INSTR);
    gap8_perf_stop();
    expect("PCCR instr with counting stopped", DELTA(PCCR(GAP8_PERF_INSTR), ADDI_100, buf), 0);
    gap8_perf_reset();
    expect("PCCR instr after reset", gap8_perf_read(GAP8_PERF_INSTR), 0);
    expect("PCCR loads after reset", gap8_perf_read(GAP8_PERF_LD), 0);

    printf("%d failures\n", failures);
    return failures;
}
