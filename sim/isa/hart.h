#pragma once
// The architectural state of one RI5CY core plus its cycle counter: what the
// instruction semantics read and write.
#include <cstdint>

#include "sim/isa/core_stats.h"
#include "sim/isa/csr_state.h"
#include "sim/mem/bus.h"
#include "sim/mem/core_clock.h"

namespace gap8 {

/// The two hardware-loop register sets of Xpulpv2 (gap8.md B2), as GVSoC's pulp_v2.hpp models them:
/// the instruction at end[i] is the last of the body (inclusive end); when it has executed and
/// count[i] != 0, count[i] is decremented and, if still non-zero, execution goes back to start[i].
/// So count n runs the body n times, and count 0 leaves the loop inactive: the body runs once, as
/// straight-line code. Loop 0 is checked first; loop 1 only when loop 0 did not jump back.
struct HwLoops {
    static constexpr uint32_t kIdle = 1; ///< an odd address: no instruction is there
    uint32_t start[2] = {}, end[2] = {}, count[2] = {};
    /// end[i] while count[i] != 0, else kIdle: the core compares the pc with these two while armed.
    uint32_t watch[2] = {kIdle, kIdle};
    bool armed = false; ///< a loop is active: the one test the core makes per instruction

    void update(unsigned i) {
        watch[i] = count[i] ? end[i] : kIdle;
        armed = watch[0] != kIdle || watch[1] != kIdle;
    }
    /// The instruction at `pc`, a watched loop end, has executed and continues at `next`:
    /// the loop's decision (which overrides `next`, even a branch target, while iterations remain).
    uint32_t at_end(uint32_t pc, uint32_t next) {
        for (unsigned i = 0; i < 2; ++i) {
            if (watch[i] != pc) continue;
            if (--count[i] != 0) return start[i];
            update(i);
        }
        return next;
    }
};

struct Hart {
    uint32_t x[32] = {};
    uint32_t pc = 0;
    uint64_t cycles = 0; ///< in this core's clock domain
    CoreClock clock;     ///< the run loop's limit and why a device stopped it
    /// A memory access may start only while cycles < this: a cluster core waits here for the
    /// others to catch up, so that shared memory sees requests in time order (FC: never).
    uint64_t mem_sync_limit = ~uint64_t{0};
    /// The same for an instruction that reaches a device (Decoded::kStrict): no look-ahead there.
    uint64_t strict_sync_limit = ~uint64_t{0};
    bool branch_taken = false; ///< set by every conditional branch, read by the core right after
    Bus* bus = nullptr;
    CsrState csr;
    CoreStats stats;
    HwLoops hwloop;
};

/// CSR access for the Zicsr semantics; throws Trap (illegal instruction, tval = `insn_bits`)
/// for an unknown CSR or a write to a read-only one.
uint32_t csr_read(Hart& hart, uint32_t number, uint32_t insn_bits);
void csr_write(Hart& hart, uint32_t number, uint32_t value, uint32_t insn_bits);
/// Value of GAP8 performance event `event` (gap8.md F) since reset.
uint64_t perf_event_count(Hart& hart, unsigned event);
/// Takes a trap: mepc, mcause, mtval, mstatus; returns the handler address.
uint32_t enter_trap(Hart& hart, uint32_t cause, uint32_t tval, uint32_t pc);
/// mret: restores mstatus.MIE and returns mepc.
uint32_t leave_trap(Hart& hart);

} // namespace gap8
