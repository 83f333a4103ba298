#pragma once
// One window of a memory map: where it is and what an access to it costs.
#include <cstdint>

namespace gap8 {

/// One memory or peripheral window of a memory map. Zero until loaded from the configuration
/// (the values are in configs/gap8.yaml, not here).
struct RegionParams {
    uint32_t base = 0;
    uint32_t size_bytes = 0;
    /// Extra cycles (of the requester's clock) that an access to this region adds.
    uint32_t latency_cycles = 0;
};

} // namespace gap8
