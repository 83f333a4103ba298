#include "sim/udma/hyper_timing.h"

#include <stdexcept>

#include <fmt/format.h>

namespace gap8 {

uint32_t hyper_burst_overhead_bus_clocks(const UdmaHyperParams& p) {
    return p.command_address_bus_clocks + p.initial_latency_bus_clocks * (p.double_latency ? 2 : 1);
}

uint32_t hyper_max_burst_bytes(const UdmaHyperParams& p, uint64_t soc_hz) {
    const uint64_t cs_low_clocks =
        uint64_t{p.max_cs_low_ns} * soc_hz / (uint64_t{p.bus_clock_divider} * 1000000000u);
    const uint64_t overhead = hyper_burst_overhead_bus_clocks(p);
    if (cs_low_clocks <= overhead) return 0;
    const uint64_t bytes = (cs_low_clocks - overhead) * p.bytes_per_bus_clock;
    return bytes > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(bytes);
}

uint64_t hyper_min_soc_hz(const UdmaHyperParams& p) {
    if (p.max_cs_low_ns == 0) return 0;
    const uint64_t need =
        (uint64_t{hyper_burst_overhead_bus_clocks(p)} + 1) * p.bus_clock_divider * 1000000000u;
    return (need + p.max_cs_low_ns - 1) / p.max_cs_low_ns;
}

HyperTransferTiming hyper_transfer_timing(const UdmaHyperParams& p, uint64_t soc_hz, uint32_t bytes) {
    const uint32_t max_burst = hyper_max_burst_bytes(p, soc_hz);
    if (max_burst == 0)
        throw std::invalid_argument(fmt::format("HyperBus clock {} Hz (SoC {} Hz / {}) is too slow: a "
                                                "burst's {} latency clocks exceed tCSM {} ns",
                                                soc_hz / p.bus_clock_divider, soc_hz, p.bus_clock_divider,
                                                hyper_burst_overhead_bus_clocks(p), p.max_cs_low_ns));
    const uint32_t b = p.bytes_per_bus_clock;
    const uint32_t bursts = bytes == 0 ? 0 : (bytes - 1) / max_burst + 1;
    const uint32_t full = bursts == 0 ? 0 : bursts - 1;
    const uint32_t last = bytes - full * max_burst;
    const uint64_t data_clocks = uint64_t{full} * ((max_burst + b - 1) / b) + (last + b - 1) / b;
    const uint64_t bus_clocks = uint64_t{bursts} * hyper_burst_overhead_bus_clocks(p) + data_clocks;
    return {.cycles = p.setup_latency_cycles + uint64_t{p.bus_clock_divider} * bus_clocks,
            .bursts = bursts,
            .max_burst_bytes = max_burst};
}

} // namespace gap8
