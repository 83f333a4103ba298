// A frequency change during a run (DVFS) takes effect everywhere at once: two inferences of Tiny-PULP-Dronet,
// and between them both clocks halve (ClockDomain::set_frequency through a FrequencyChange hook). From the
// change on, the FC's cycles take the new period, the cluster's cores run the same cycles in twice the
// time, the layer markers count cycles at the new frequencies, the power model's per-cycle background costs
// the same per cycle (half per second) while leakage costs the same per second, and the report's cycles
// follow. A consumer that had copied a frequency before the run would fail each of these.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "sim/engine/frequency_change.h"
#include "sim/session/network_report.h"

using namespace gap8;

namespace {

run::RunSpec two_frames() {
    run::RunSpec spec;
    spec.variant = {net::Block::ResBlock, 0.125, false};
    spec.platform = load_params(default_config()); // FC 250 MHz, cluster 175 MHz
    spec.frames = 2;
    return spec;
}

double part_J(const run::FrameResult& f, const std::string& what, bool fc) {
    for (const auto& [name, e] : f.energy_parts)
        if (name == what) return fc ? e.fc_J : e.cl_J;
    FAIL("no energy part " << what);
    return 0;
}

uint64_t cycles_at(TimePs t0, TimePs t1, double mhz) {
    return uint64_t(std::llround(double(t1 - t0) * mhz * 1e-6));
}

} // namespace

TEST_CASE("dvfs: halving both clocks between two inferences takes effect everywhere at once",
          "[dvfs][network]") {
    const run::RunSpec spec = two_frames();
    const run::NetworkRunResult base = run::run_network(spec);
    REQUIRE(base.frames.size() == 2);
    REQUIRE(base.fc_clock.segments().size() == 1);
    // Between the two inferences: the first one's last marker and the second one's first.
    const TimePs at = (base.frames[0].end_ps + base.frames[1].start_ps) / 2;

    const run::NetworkRunResult r = run::run_network(spec, {}, [&](Gap8Soc& soc) -> std::shared_ptr<void> {
        auto hooks = std::make_shared<std::pair<FrequencyChange, FrequencyChange>>(
            FrequencyChange(soc.fc_domain(), at, 125'000'000),
            FrequencyChange(soc.cluster().domain(), at, 87'500'000));
        soc.scheduler().add_hook(hooks->first);
        soc.scheduler().add_hook(hooks->second);
        return hooks;
    });
    REQUIRE(r.sim.end == RunResult::End::Exited);
    REQUIRE(r.frames.size() == 2);
    const run::FrameResult &f0 = r.frames[0], &f1 = r.frames[1];

    // The domains changed once, at the hook's time.
    REQUIRE(r.fc_clock.segments().size() == 2);
    REQUIRE(r.cl_clock.segments().size() == 2);
    const ClockDomain::Segment fc_change = r.fc_clock.segments()[1];
    CHECK(fc_change.frequency_hz == 125'000'000);
    CHECK(fc_change.start_ps >= at);
    CHECK(fc_change.start_ps < at + 8000);
    CHECK(r.cl_clock.segments()[1].frequency_hz == 87'500'000);
    // The first inference ran before the change, exactly as without it; the second after it.
    CHECK(f0.end_ps == base.frames[0].end_ps);
    CHECK(f0.cluster_cycles == base.frames[0].cluster_cycles);
    REQUIRE(f1.start_ps > r.cl_clock.segments()[1].start_ps);

    SECTION("the cores' timing: the FC's cycles after the change take 8 ns, the cluster's the same cycles in "
            "twice the time") {
        CHECK(r.end_ps == fc_change.start_ps + (r.fc_cycles_total - fc_change.first_cycle) * 8000);
        const double time_ratio =
            double(f1.end_ps - f1.start_ps) / double(base.frames[1].end_ps - base.frames[1].start_ps);
        CHECK(time_ratio > 1.9);
        CHECK(time_ratio < 2.1);
        const double cycle_ratio = double(f1.cluster_cycles) / double(base.frames[1].cluster_cycles);
        CHECK(cycle_ratio > 0.95);
        CHECK(cycle_ratio < 1.05);
    }

    SECTION("the markers count cycles at the frequency in effect") {
        CHECK(f0.cluster_cycles == cycles_at(f0.start_ps, f0.end_ps, 175));
        CHECK(f0.fc_cycles == cycles_at(f0.start_ps, f0.end_ps, 250));
        CHECK(f1.cluster_cycles == cycles_at(f1.start_ps, f1.end_ps, 87.5));
        CHECK(f1.fc_cycles == cycles_at(f1.start_ps, f1.end_ps, 125));
        for (const run::LayerStats& l : f1.layers) {
            CHECK(l.cluster_cycles == cycles_at(l.start_ps, l.end_ps, 87.5));
            CHECK(l.fc_cycles == cycles_at(l.start_ps, l.end_ps, 125));
        }
    }

    SECTION("the power model: background per SoC cycle, leakage per second") {
        const double bg0 = part_J(f0, "SoC background", true), bg1 = part_J(f1, "SoC background", true);
        CHECK(bg1 / double(f1.fc_cycles) == Approx(bg0 / double(f0.fc_cycles)).epsilon(1e-4));
        const double s0 = double(f0.end_ps - f0.start_ps), s1 = double(f1.end_ps - f1.start_ps);
        CHECK(bg1 / s1 == Approx(0.5 * bg0 / s0).epsilon(1e-4));
        // Leakage is power: the same per second at either clock (the cluster's is counted in its cycles).
        CHECK(part_J(f1, "SoC leakage", true) / s1 ==
              Approx(part_J(f0, "SoC leakage", true) / s0).epsilon(1e-9));
        CHECK(part_J(f1, "cluster leakage", false) / s1 ==
              Approx(part_J(f0, "cluster leakage", false) / s0).epsilon(1e-4));
        // The cluster's background is per powered cycle: the same per cycle, half per second.
        const double cb0 = part_J(f0, "cluster background", false),
                     cb1 = part_J(f1, "cluster background", false);
        CHECK(cb1 / double(f1.cluster_cycles) == Approx(cb0 / double(f0.cluster_cycles)).epsilon(1e-3));
    }

    SECTION("the report: every layer's cycles at the frequency it ran at, the clocks the run started at") {
        const nlohmann::ordered_json j = session::network_report_json(r, {});
        CHECK(j["fc_mhz"] == 250.0);
        CHECK(j["cl_mhz"] == 175.0);
        for (size_t f = 0; f < 2; ++f)
            for (const auto& l : j["frames"][f]["layers"]) {
                const TimePs t0 = l["start_ps"], t1 = l["end_ps"];
                CHECK(uint64_t(l["cluster_cycles"]) == cycles_at(t0, t1, f == 0 ? 175 : 87.5));
            }
        const std::string text = session::network_report_text(r, {});
        CHECK(text.find("clocks   FC 250 MHz, cluster 175 MHz") != std::string::npos);
    }
}
