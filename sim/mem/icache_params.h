#pragma once
// The parameters of an instruction cache (sim/mem/icache.h).
#include <cstdint>

namespace gap8 {

/// Instruction cache geometry and refill cost. Zero until loaded from the configuration (the
/// values are in configs/gap8.yaml, not here).
struct IcacheParams {
    bool enabled = false;
    uint32_t size_bytes = 0;
    uint32_t ways = 0;
    uint32_t line_bytes = 0;
    /// Cycles a miss stalls the fetch while the line is refilled from L2.
    uint32_t refill_latency_cycles = 0;
};

} // namespace gap8
