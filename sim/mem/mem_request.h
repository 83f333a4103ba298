#pragma once
// One request type for every initiator (cores, DMA) and every target.
#include <cstdint>

#include "sim/engine/time.h"

namespace gap8 {

struct MemRequest {
    uint32_t addr = 0;   ///< global address
    uint32_t offset = 0; ///< offset inside the target region
    uint32_t size = 4;   ///< bytes: 1, 2 or 4
    uint32_t data = 0;   ///< store data, or load result
    bool is_write = false;
    uint32_t latency_cycles = 0; ///< accumulated on the way, in the initiator's cycles
    TimePs time_ps = 0;          ///< when the initiator issues it
    uint32_t initiator = 0;      ///< hart id of the requesting core
    /// Set by a device: the initiator sleeps (clock-gated) until the device wakes it through a
    /// CoreWaker, which also delivers the load's value. No latency is added now.
    bool wait = false;
    /// Set by a device: the initiator goes back to its scheduler after this instruction (its
    /// access changed what other components do, e.g. it started the cluster).
    bool yield = false;
    /// Set by a device that refuses the access (access() returns false) and can say why, e.g. "is
    /// BOOTADDR of cluster core 5, and the cluster has 4 cores"; it points into the device and is read at
    /// once.
    const char* refusal = nullptr;
};

} // namespace gap8
