#include "platform/gap8/l3_clock.h"

#include <fmt/format.h>

#include "sim/udma/hyper_timing.h"

namespace gap8 {

uint64_t fc_clock_hz(const ClockParams& clocks) { return static_cast<uint64_t>(clocks.fc_mhz * 1e6 + 0.5); }

double l3_min_fc_mhz(const PeripheralParams& periph) {
    return static_cast<double>(hyper_min_soc_hz(periph.hyper)) / 1e6;
}

std::string l3_clock_problem(const Gap8Params& p) {
    const UdmaHyperParams& h = p.periph.hyper;
    if (hyper_max_burst_bytes(h, fc_clock_hz(p.clocks)) > 0) return {};
    return fmt::format(
        "clocks.fc_mhz {}: the HyperRAM (L3) needs an FC clock of at least {} MHz: a burst keeps CS low at "
        "most tCSM = {} ns (periph.hyperram.max_cs_low_ns) and spends {} HyperBus clocks before its data "
        "(command/address {} + latency {} x {}), each {} FC cycles (periph.udma.hyper.bus_clock_divider), "
        "so ({} + 1) x {} FC cycles must fit in {} ns",
        p.clocks.fc_mhz, l3_min_fc_mhz(p.periph), h.max_cs_low_ns, hyper_burst_overhead_bus_clocks(h),
        h.command_address_bus_clocks, h.initial_latency_bus_clocks, h.double_latency ? 2 : 1,
        h.bus_clock_divider, hyper_burst_overhead_bus_clocks(h), h.bus_clock_divider, h.max_cs_low_ns);
}

} // namespace gap8
