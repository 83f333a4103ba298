/* Synchronous traps into a machine-mode handler: mtvec points at trap_entry
 * (trap_entry.S), which calls trap_handler below. ecall must trap with mcause
 * 11 and ebreak (4-byte and compressed c.ebreak) with mcause 3, each with mepc
 * at the trapping instruction; the handler skips it (2 or 4 bytes, from the
 * instruction's low bits) and returns with mret. Also checks that registers
 * survive a trap and that mtvec and mscratch read back. */
#include <gap8/runtime.h>

#include <stdint.h>

void trap_entry(void);

#define MAX_TRAPS 8
static volatile uint32_t trap_count;
static volatile uint32_t trap_mcause[MAX_TRAPS], trap_mepc[MAX_TRAPS], trap_length[MAX_TRAPS];

uint32_t trap_handler(uint32_t mcause, uint32_t mepc);
uint32_t trap_handler(uint32_t mcause, uint32_t mepc) {
    uint32_t parcel = *(const volatile uint16_t*)mepc;
    uint32_t length = (parcel & 3) == 3 ? 4 : 2;
    uint32_t n = trap_count;
    if (n < MAX_TRAPS) {
        trap_mcause[n] = mcause;
        trap_mepc[n] = mepc;
        trap_length[n] = length;
    }
    trap_count = n + 1;
    return mepc + length;
}

static const char* cause_name(uint32_t mcause) {
    switch (mcause) {
    case 2: return "illegal instruction";
    case 3: return "breakpoint";
    case 11: return "environment call from M-mode";
    default: return "unexpected";
    }
}

/* Runs `insn` (one instruction, assembled with or without RVC) and checks the trap it raises. */
#define TRAP_AT(label, options, insn, want_cause, want_length)                                               \
    do {                                                                                                     \
        uint32_t before = trap_count, at;                                                                    \
        __asm__ volatile("la %0, 1f\n\t.option push\n\t" options "\n1:\n\t" insn "\n\t.option pop"           \
                         : "=&r"(at)                                                                         \
                         :                                                                                   \
                         : "memory");                                                                        \
        check_trap(label, before, at, want_cause, want_length);                                              \
    } while (0)

static int failures;

static void check_trap(const char* label, uint32_t before, uint32_t at, uint32_t want_cause,
                       uint32_t want_length) {
    if (trap_count != before + 1) {
        printf("%s: %u traps instead of 1\n", label, (unsigned)(trap_count - before));
        failures++;
        return;
    }
    uint32_t cause = trap_mcause[before], mepc = trap_mepc[before], length = trap_length[before];
    int ok = cause == want_cause && mepc == at && length == want_length;
    printf("%s: mcause %u (%s), mepc %s, %u bytes skipped: %s\n", label, (unsigned)cause, cause_name(cause),
           mepc == at ? "at the instruction" : "WRONG", (unsigned)length, ok ? "ok" : "WRONG");
    if (!ok) failures++;
}

int main(void) {
    uint32_t mtvec;
    __asm__ volatile("csrw mtvec, %0" ::"r"(trap_entry));
    __asm__ volatile("csrr %0, mtvec" : "=r"(mtvec));
    printf("mtvec reads back: %s\n", (mtvec & ~3u) == (uint32_t)trap_entry ? "yes" : "NO");

    uint32_t scratch;
    __asm__ volatile("csrw mscratch, %1\n\tcsrr %0, mscratch" : "=r"(scratch) : "r"(0xC0FFEE11u));
    printf("mscratch reads back: %s\n", scratch == 0xC0FFEE11u ? "yes" : "NO");

    TRAP_AT("ecall", ".option norvc", "ecall", 11, 4);
    TRAP_AT("ebreak", ".option norvc", "ebreak", 3, 4);
    TRAP_AT("c.ebreak", ".option rvc", "c.ebreak", 3, 2);
    TRAP_AT("ecall again", ".option norvc", "ecall", 11, 4);

    /* Values in callee- and caller-saved registers across a trap. */
    register uint32_t s2 __asm__("s2") = 0x5A5A0001u;
    register uint32_t t3 __asm__("t3") = 0x5A5A0002u;
    register uint32_t a5 __asm__("a5") = 0x5A5A0003u;
    __asm__ volatile("ecall" : "+r"(s2), "+r"(t3), "+r"(a5)::"memory");
    printf("registers survive the trap: %s\n",
           s2 == 0x5A5A0001u && t3 == 0x5A5A0002u && a5 == 0x5A5A0003u ? "yes" : "NO");

    printf("%u traps taken, %d failures\n", (unsigned)trap_count, failures);
    return failures;
}
