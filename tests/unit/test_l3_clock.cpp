// The lowest FC clock that carries HyperRAM data (sim/udma/hyper_timing.h, platform/gap8/l3_clock.h), at
// its boundary: a burst carries data at f_min, none at f_min - 1 Hz; the configuration's clock is checked
// against it before a network runs.
#include <catch2/catch.hpp>

#include "platform/gap8/default_config.h"
#include "platform/gap8/l3_clock.h"
#include "platform/gap8/load_params.h"
#include "sim/udma/hyper_timing.h"

using namespace gap8;
using Catch::Matchers::Contains;

TEST_CASE("hyper_min_soc_hz: a burst carries data at it and none 1 Hz below", "[udma]") {
    Gap8Params p = load_params(default_config());
    UdmaHyperParams h = p.periph.hyper;
    // The defaults: tCSM 4000 ns, SoC/2, 3 + 6 x 2 = 15 clocks before the data: (15 + 1) x 2 / 4 us = 8 MHz.
    CHECK(hyper_min_soc_hz(h) == 8000000);
    for (uint32_t cs_ns : {4000u, 3000u, 1234u, 7u}) {
        for (uint32_t divider : {1u, 2u, 3u}) {
            h.max_cs_low_ns = cs_ns;
            h.bus_clock_divider = divider;
            const uint64_t f = hyper_min_soc_hz(h);
            INFO("tCSM " << cs_ns << " ns, divider " << divider << ": f_min " << f << " Hz");
            CHECK(hyper_max_burst_bytes(h, f) == h.bytes_per_bus_clock);
            CHECK(hyper_max_burst_bytes(h, f - 1) == 0);
        }
    }
    h.max_cs_low_ns = 3000;
    h.bus_clock_divider = 2;
    CHECK(hyper_min_soc_hz(h) == 10666667); // 32e9 / 3000 = 10,666,666.7, rounded up
}

TEST_CASE("l3_clock_problem: the configured FC clock against the HyperRAM's floor", "[udma]") {
    Gap8Params p = load_params(default_config());
    p.clocks.fc_mhz = 8;
    CHECK(l3_clock_problem(p).empty());
    p.clocks.fc_mhz = 7.9999994; // 7,999,999 Hz as the SoC rounds it
    CHECK(l3_clock_problem(p).starts_with(
        "clocks.fc_mhz 7.9999994: the HyperRAM (L3) needs an FC clock of at least "
        "8 MHz: a burst keeps CS low at most tCSM = 4000 ns"));
    p.clocks.fc_mhz = 5;
    CHECK_THAT(l3_clock_problem(p), Contains("clocks.fc_mhz 5: ") &&
                                        Contains("(command/address 3 + latency 6 x 2)") &&
                                        Contains("so (15 + 1) x 2 FC cycles must fit in 4000 ns"));
}
