#pragma once
// The parameters of the cluster event unit (sim/periph/event_unit.h).
#include <cstdint>

namespace gap8 {

/// The cluster event unit (eu_v3, gap8.md A4/A7). Latencies in cluster cycles. Zero until
/// loaded from the configuration (the values and their sources are in configs/gap8.yaml).
struct EventUnitParams {
    /// A wait request (EVENT_WAIT, barrier trigger-and-wait, dispatch pop, mutex lock) reaches
    /// the event unit after this many cycles.
    uint32_t wait_request_latency_cycles = 0;
    /// From the event (or from the request, if the event was already there) to the core
    /// running again.
    uint32_t wakeup_latency_cycles = 0;
    uint32_t barriers = 0;
    uint32_t dispatch_fifo_depth = 0;
    uint32_t mutexes = 0;
};

} // namespace gap8
