#pragma once
// Where a core's cycles go, as the profile splits them: issue cycles ("running"), each stall cause of
// the core's counters (sim/isa/core_stats.h) and of its memory accesses (the bus windows' latencies,
// TCDM bank contention, the SoC bridge's port), and sleep. The causes add up to the core's cycles.
#include <array>
#include <cstddef>
#include <cstdint>

#include "sim/core/ri5cy_core.h"

namespace gap8::profile {

enum class Cause : uint8_t {
    Running, ///< issue cycles: one per instruction (the remainder once every other cause is counted)
    LoadUse,
    BranchTaken,
    Jump,
    JalrDependency,
    MulDiv,
    CsrSystem,
    TrapEntry,
    UnalignedTarget,
    IcacheMiss,
    ElwExtra,
    MemoryLatency,  ///< a window's load/store latency beyond the issue cycle (L2, peripherals, ...)
    TcdmContention, ///< waits for an L1 bank another core or the DMA had
    SocPortWait,    ///< waits for the cluster's SoC bridge another request held
    Sleep,          ///< clock-gated on the event unit (p.elw: barriers, DMA waits, dispatch)
    Count,
};
inline constexpr std::size_t kCauses = static_cast<std::size_t>(Cause::Count);

/// The column names of the profile, in Cause order.
inline constexpr std::array<const char*, kCauses> kCauseNames = {
    "running",          "load_use",      "branch_taken", "jump",
    "jalr_dependency",  "mul_div",       "csr_system",   "trap_entry",
    "unaligned_target", "icache_miss",   "elw_extra",    "memory_latency",
    "tcdm_contention",  "soc_port_wait", "sleep"};

using CauseCycles = std::array<uint64_t, kCauses>;

/// The core's cumulative counters of every cause but Running (which stays 0): what the profile takes
/// differences of. `sleep_cycles` is the core's sleep so far (a sleeping core's settled up to a time).
inline CauseCycles cumulative_causes(const Ri5cyCore& core, uint64_t sleep_cycles) {
    const CoreStats& s = core.hart().stats;
    CauseCycles c{};
    auto at = [&](Cause k) -> uint64_t& { return c[static_cast<std::size_t>(k)]; };
    at(Cause::LoadUse) = s.load_use_stall_cycles;
    at(Cause::BranchTaken) = s.branch_taken_stall_cycles;
    at(Cause::Jump) = s.jump_stall_cycles;
    at(Cause::JalrDependency) = s.jalr_dependency_stall_cycles;
    at(Cause::MulDiv) = s.muldiv_stall_cycles;
    at(Cause::CsrSystem) = s.csr_stall_cycles;
    at(Cause::TrapEntry) = s.trap_entry_cycles;
    at(Cause::UnalignedTarget) = s.unaligned_target_stall_cycles;
    at(Cause::IcacheMiss) = s.icache_stall_cycles;
    at(Cause::ElwExtra) = s.elw_extra_cycles;
    uint64_t mem = 0, contention = 0, port = 0;
    for (const Region& r : core.bus().regions()) {
        mem += r.stats.load_stall_cycles + r.stats.store_stall_cycles;
        contention += r.stats.contention_cycles;
        port += r.stats.port_wait_cycles;
    }
    at(Cause::MemoryLatency) = mem - contention - port;
    at(Cause::TcdmContention) = contention;
    at(Cause::SocPortWait) = port;
    at(Cause::Sleep) = sleep_cycles;
    return c;
}

} // namespace gap8::profile
