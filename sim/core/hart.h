#pragma once
// The architectural state of one RI5CY core plus its cycle counter: what the
// instruction semantics read and write.
#include <cstdint>

#include "sim/core/core_stats.h"
#include "sim/core/csr_state.h"
#include "sim/mem/bus.h"

namespace gap8 {

struct Hart {
    uint32_t x[32] = {};
    uint32_t pc = 0;
    uint64_t cycles = 0;       ///< in this core's clock domain
    uint64_t cycle_limit = 0;  ///< the run loop returns once cycles reach it (0: stop now)
    /// A memory access may start only while cycles < this: a cluster core waits here for the
    /// others to catch up, so that shared memory sees requests in time order (FC: never).
    uint64_t mem_sync_limit = ~uint64_t{0};
    uint8_t stop_flags = 0; ///< why a device ended the run loop (BusClient::kStop*)
    bool branch_taken = false; ///< set by every conditional branch, read by the core right after
    Bus* bus = nullptr;
    CsrState csr;
    CoreStats stats;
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
