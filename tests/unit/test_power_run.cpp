// The power of a whole simulated inference (Tiny-PULP-Dronet gamma 0.125 without by-pass): energy is
// conserved (the samples, the layers and the two domains each add up to the total), the layer pad's edges
// in the sampled DI1 fall on the run's layer boundaries, the cluster draws nothing before the FC starts
// it, and the same run gives the same waveform.
#include <catch2/catch.hpp>

#include "kernels/run/network_run.h"
#include "kernels/run/power_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "platform/gap8/opp_presets.h"
#include "sim/power/power_config.h"
#include "sim/trace/power_trace.h"
#include "tests/support/test_machine.h"

using namespace gap8;

namespace {

run::NetworkRunResult simulate(uint32_t rate, int frames = 1) {
    config::Config cfg = default_config();
    apply_opp(cfg, "energy-efficient", "test");
    run::RunSpec spec;
    spec.variant = {net::Block::ResBlock, 0.125, false};
    spec.platform = load_params(cfg);
    spec.sample_rate_Hz = rate;
    spec.frames = frames;
    return run::run_network(spec);
}

double sum(const std::vector<double>& v) {
    double s = 0;
    for (double x : v)
        s += x;
    return s;
}

} // namespace

TEST_CASE("power run: samples, layers and domains each add up to the total", "[power][network]") {
    const run::NetworkRunResult r = simulate(64000, 2);
    REQUIRE(r.frames.size() == 2);
    const trace::PowerSeries& s = r.power_series;
    // The windows cover the run: ceil(end / period) samples, the last one partial.
    trace::TraceInfo info;
    info.sample_rate_Hz = 64000;
    const TimePs period = info.sample_period_ps();
    CHECK(s.samples() == (r.end_ps + period - 1) / period);
    CHECK(sum(s.fc_J) == Approx(r.energy.fc_J).epsilon(1e-9));
    CHECK(sum(s.cl_J) == Approx(r.energy.cl_J).epsilon(1e-9));
    CHECK(r.energy.total_J() == Approx(r.energy.fc_J + r.energy.cl_J).epsilon(1e-15));
    for (const run::FrameResult& f : r.frames) {
        power::DomainEnergy layers;
        for (const run::LayerStats& l : f.layers) {
            CHECK(l.energy.fc_J > 0);
            CHECK(l.energy.cl_J > 0);
            layers += l.energy;
        }
        CHECK(layers.fc_J == Approx(f.energy.fc_J).epsilon(1e-12));
        CHECK(layers.cl_J == Approx(f.energy.cl_J).epsilon(1e-12));
        // An inference is part of the run: less energy than the whole, and most of the cluster's.
        CHECK(f.energy.total_J() < r.energy.total_J());
        CHECK(f.energy.cl_J > 0.4 * r.energy.cl_J);
    }
}

TEST_CASE("power run: DI1 toggles at the layer boundaries, DI2 is high during the inferences",
          "[power][network]") {
    const run::NetworkRunResult r = simulate(64000, 2);
    const trace::PowerSeries& s = r.power_series;
    trace::TraceInfo info;
    info.sample_rate_Hz = 64000;
    const TimePs period = info.sample_period_ps();
    // Every layer boundary shows in the window that holds it: its level differs from the one before.
    const auto window = [period](TimePs t) { return (t + period - 1) / period - 1; };
    std::vector<uint64_t> boundaries;
    for (const run::FrameResult& f : r.frames) {
        boundaries.push_back(window(f.layers.front().start_ps));
        for (const run::LayerStats& l : f.layers)
            boundaries.push_back(window(l.end_ps));
    }
    std::vector<uint64_t> edges;
    for (size_t k = 1; k < s.samples(); ++k)
        if (s.di1[k] != s.di1[k - 1]) edges.push_back(k);
    CHECK(edges == boundaries);
    // The series' layers are the intervals between them, named after the network's layers.
    REQUIRE(s.layers.size() == 2 * r.frames[0].layers.size());
    for (size_t i = 0; i < s.layers.size(); ++i) {
        const run::LayerStats& l = r.frames[i / 9].layers[i % 9];
        CHECK(s.layers[i].name == l.name);
        CHECK(s.layers[i].first_sample == window(l.start_ps));
        CHECK(s.layers[i].end_sample == window(l.end_ps));
    }
    // DI2 (the frame pad) is high over each inference's layers.
    for (const trace::Marker& m : s.layers)
        for (uint64_t k = m.first_sample; k < m.end_sample; ++k)
            REQUIRE(s.di2[k] == 1);
    // Low before the first offload: every sample whose window ends before the set-up does (a DI level is
    // its window's end level; at FC 50 MHz the set-up is 15.58 us, about one 64 kSps window, so whether
    // sample 0 is low depends on the boot code's length), and at the end.
    REQUIRE(r.setup_ps);
    REQUIRE(r.offload_ps);
    for (uint64_t k = 0; TimePs(k + 1) * period <= *r.setup_ps; ++k)
        CHECK(s.di2[k] == 0);
    CHECK(s.di2[size_t((*r.setup_ps + *r.offload_ps) / period)] == 1);
    CHECK(s.di2.back() == 0);
}

TEST_CASE("power run: during the inference the cluster draws at least its leakage", "[power][network]") {
    const run::NetworkRunResult r = simulate(64000);
    const trace::PowerSeries& s = r.power_series;
    trace::TraceInfo info;
    info.sample_rate_Hz = 64000;
    const double period_s = info.sample_period_s();
    REQUIRE(s.samples() > 10);
    for (size_t k = s.layers.front().first_sample; k < s.layers.back().end_sample; ++k)
        REQUIRE(s.cl_J[k] >= r.cl_leakage_W * period_s * (1 - 1e-9));
}

TEST_CASE("power run: sampling the trace does not change a cycle of the run", "[power][network]") {
    const run::NetworkRunResult plain = simulate(0);
    CHECK(plain.power_series.samples() == 0);
    for (const uint32_t rate : {1000u, 64000u}) {
        INFO(rate << " Sps");
        const run::NetworkRunResult sampled = simulate(rate);
        CHECK(sampled.end_ps == plain.end_ps);
        REQUIRE(sampled.frames.size() == plain.frames.size());
        for (size_t i = 0; i < plain.frames[0].layers.size(); ++i) {
            CHECK(sampled.frames[0].layers[i].cluster_cycles == plain.frames[0].layers[i].cluster_cycles);
            CHECK(sampled.frames[0].layers[i].energy.total_J() == plain.frames[0].layers[i].energy.total_J());
        }
    }
}

TEST_CASE("power run: the same run gives the same waveform, sample for sample", "[power][network]") {
    const run::NetworkRunResult a = simulate(16000), b = simulate(16000);
    CHECK(a.power_series.fc_J == b.power_series.fc_J);
    CHECK(a.power_series.cl_J == b.power_series.cl_J);
    CHECK(a.power_series.di1 == b.power_series.di1);
    CHECK(a.energy.total_J() == b.energy.total_J());
}

TEST_CASE("power: a program that never starts the cluster leaves it power-gated: no cluster energy",
          "[power][programs]") {
    const std::string hello = std::string(GAP8SIM_BINARY_DIR) + "/examples/hello.elf";
    Gap8Soc soc(test::default_params(), nullptr);
    soc.load(loader::read_elf(hello));
    const power::PowerModel m(power::default_power_params(), run::power_point(soc), soc.activity());
    const power::PowerSnapshot start = m.snapshot(0);
    const RunResult r = soc.run(2'000'000'000);
    REQUIRE(r.end == RunResult::End::Exited);
    const power::DomainEnergy e = m.energy(start, m.snapshot(r.time_ps));
    CHECK(e.cl_J == 0);
    CHECK(e.fc_J > m.fc_leakage_W() * double(r.time_ps) * 1e-12); // leakage and the FC's work
}
