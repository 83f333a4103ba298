// gap8sim trace compare: a "measured" trace made from a simulated-looking one by an offset, a gain, noise and
// a dropped DI1 edge, at another sample rate; the comparison recovers offset and gain and flags the edge.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/trace/compare_plot.h"
#include "sim/trace/trace_compare.h"
#include "tests/support/run_like_trace.h"

using namespace gap8::trace;
using gap8::test::run_like_trace;
using gap8::test::RunLikeSpec;

namespace {

/// The simulated trace: 64 kSps, the toggle convention.
RunLikeSpec simulated_spec(int frames = 1) {
    RunLikeSpec s;
    s.frames = frames;
    return s;
}

/// The "measured" one: 3.7 ms of idle before, currents x 1.08, 1 % noise, at `rate`, 5 ms of idle after.
RunLikeSpec measured_spec(uint32_t rate, int frames = 1) {
    RunLikeSpec m = simulated_spec(frames);
    m.rate_Hz = rate;
    m.offset_ms = 3.7;
    m.gain = 1.08;
    m.noise = 0.01;
    m.comment = false; // a logger's file has no layer names
    m.tail_ms = 5; // the recording goes on after the run (at 1 kSps the last edge needs a sample after it)
    return m;
}

/// Renames the channels of domain `from` (1 or 2) to domain 3, which no one compares.
void remove_domain(Trace& t, int from) {
    for (Channel& ch : t.info.channels)
        if (ch.name.size() >= 2 && ch.name[1] == char('0' + from) && (ch.name[0] == 'V' || ch.name[0] == 'I'))
            ch.name[1] = '3';
}

} // namespace

TEST_CASE("compare: offset, gain and a dropped DI1 edge, measured at 10 kSps and 1 kSps",
          "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    for (uint32_t rate : {10000u, 1000u}) {
        INFO("measured at " << rate << " Sps");
        RunLikeSpec ms = measured_spec(rate);
        ms.drop_edges = {4}; // between conv3 (layer 3) and conv4 (layer 4)
        Trace meas = run_like_trace(ms);
        CompareResult r = compare_traces(meas, sim, "meas", "sim");
        double dt = meas.info.sample_period_s();
        CHECK(r.method == "di1");
        CHECK(r.power);
        CHECK(r.domains == std::vector<std::string>{"fc", "cl"});
        CHECK(std::fabs(r.offset_s - 3.7e-3) <= dt);
        CHECK(r.gain == Approx(1.08).epsilon(0.01));
        CHECK(r.power_ratio == Approx(1.08).epsilon(0.01));
        REQUIRE(r.domain_gain.size() == 2);
        CHECK(r.domain_gain[0] == Approx(1.08).epsilon(0.01));
        CHECK(r.domain_gain[1] == Approx(1.08).epsilon(0.01));
        CHECK(r.sim_edges == 10);
        CHECK(r.meas_edges == 9);
        CHECK(r.matched_edges == 9);
        CHECK(r.extra_edges == 0);
        REQUIRE(r.missing_edges.size() == 1);
        const MissingEdge& e = r.missing_edges[0];
        CHECK(e.edge == 4);
        CHECK(e.ends == 3);
        CHECK(e.starts == 4);
        CHECK(e.ends_name == "conv3");
        CHECK(e.starts_name == "conv4");
        auto edges = gap8::test::run_like_edges_s(ms);
        CHECK(std::fabs(e.expected_meas_time_s - (edges[4] + 3.7e-3)) <= dt);
        // 9 layers, conv3 and conv4 merged into one row.
        REQUIRE(r.layers.size() == 8);
        CHECK(r.layers[3].name == "conv3+conv4");
        CHECK(r.layers[3].sim_layers == std::vector<size_t>{3, 4});
        CHECK(r.layers[3].sim_duration_s ==
              Approx((3.3 + 5.6) * 1e-3).margin(2 * sim.info.sample_period_s()));
        for (const LayerComparison& row : r.layers) {
            INFO(row.name);
            REQUIRE(row.meas_duration_s);
            // The measured edges are in the measured samples that hold them.
            CHECK(std::fabs(*row.meas_duration_s - row.sim_duration_s) <= 2 * dt);
            // At 10 kSps each layer's energy is the gain within 2 %; at 1 kSps the samples are as long as the
            // shortest layers, and a window shared by two layers splits only in proportion.
            if (rate == 10000) CHECK(row.meas_energy_J / row.sim_energy_J == Approx(1.08).epsilon(0.02));
        }
        CHECK(r.notes.size() == 1);
        CHECK(r.totals.sim_layers.size() == 9);
        CHECK(r.totals.meas_energy_J / r.totals.sim_energy_J == Approx(1.08).epsilon(0.01));
    }
}

TEST_CASE("compare: identical traces give offset 0, gain 1, no differences", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    CompareResult r = compare_traces(sim, sim, "a", "b");
    CHECK(r.offset_s == Approx(0).margin(1e-12));
    CHECK(r.offset_estimate == "edge-windows");
    CHECK(r.gain == Approx(1.0).epsilon(1e-12));
    CHECK(r.missing_edges.empty());
    REQUIRE(r.layers.size() == 9);
    for (const auto& row : r.layers) {
        CHECK(*row.meas_duration_s == Approx(row.sim_duration_s).epsilon(1e-9));
        CHECK(row.meas_energy_J == Approx(row.sim_energy_J).epsilon(1e-9));
    }
}

TEST_CASE("compare: two frames, an edge dropped in the second", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec(2));
    RunLikeSpec ms = measured_spec(10000, 2);
    ms.gap_ms = 3.0;      // the measured frames are further apart: the time between frames is not compared
    ms.drop_edges = {16}; // frame 1's edge 6: between add5 (layer 14) and conv6 (layer 15)
    Trace meas = run_like_trace(ms);
    CompareResult r = compare_traces(meas, sim, "meas", "sim");
    // The pairs' offsets are 3.7 ms in frame 0 (10) and 5.2 ms in frame 1 (9): no common window, the median.
    CHECK(r.offset_estimate == "median");
    CHECK(std::fabs(r.offset_s - 3.7e-3) <= meas.info.sample_period_s());
    REQUIRE(r.missing_edges.size() == 1);
    CHECK(r.missing_edges[0].edge == 16);
    CHECK(r.missing_edges[0].ends == 14);
    CHECK(r.missing_edges[0].starts == 15);
    REQUIRE(r.layers.size() == 17);
    CHECK(r.layers[14].name == "add5+conv6");
    CHECK(r.layers[14].sim_layers == std::vector<size_t>{14, 15});
    CHECK(r.gain == Approx(1.08).epsilon(0.01));
    // The second frame's rows follow the measured edges, 1.5 ms later than the simulated gap says.
    CHECK(r.layers[9].meas_start_s - r.layers[9].sim_start_s ==
          Approx(3.7e-3 + 1.5e-3).margin(meas.info.sample_period_s()));
    CHECK(*r.layers[9].meas_duration_s ==
          Approx(r.layers[9].sim_duration_s).margin(2 * meas.info.sample_period_s()));
}

TEST_CASE("compare: measured layers 10 % longer, one 30 % shorter, and a dropped edge", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    RunLikeSpec ms = measured_spec(1000);
    for (double& l : ms.layer_ms)
        l *= 1.1;
    ms.layer_ms[5] = 2.8 * 0.7;
    ms.drop_edges = {7}; // between conv6 and conv7
    Trace meas = run_like_trace(ms);
    double dt = meas.info.sample_period_s();
    CompareResult r = compare_traces(meas, sim, "meas", "sim");
    REQUIRE(r.missing_edges.size() == 1);
    CHECK(r.missing_edges[0].edge == 7);
    REQUIRE(r.layers.size() == 8);
    CHECK(r.layers[6].name == "conv6+conv7");
    for (size_t i = 0; i < r.layers.size(); ++i) {
        INFO(r.layers[i].name);
        double scale = i == 5 ? 0.7 : 1.1;
        CHECK(*r.layers[i].meas_duration_s == Approx(r.layers[i].sim_duration_s * scale).margin(2 * dt));
    }
    // The span is the run plus the simulated idle before (0.8 ms) and after (1.2 ms): the model's energies.
    RunLikeSpec ss = simulated_spec();
    double idle_W = (ss.idle_fc_mW + ss.idle_cl_mW) * 1e-3, sim_J = idle_W * 2e-3, meas_J = sim_J;
    for (size_t l = 0; l < 9; ++l) {
        double p_W = (ss.fc_mW[l] + ss.cl_mW[l]) * 1e-3;
        sim_J += p_W * ss.layer_ms[l] * 1e-3, meas_J += p_W * ms.layer_ms[l] * 1e-3;
    }
    CHECK(r.gain == Approx(1.08 * meas_J / sim_J).epsilon(0.01));
    double sim_span = r.sim_span_end_s - r.sim_span_start_s,
           meas_span = r.meas_span_end_s - r.meas_span_start_s;
    CHECK(meas_span == Approx(sim_span + (41.0 * 0.1 - 2.8 * 0.4) * 1e-3).margin(2 * dt));
    CHECK(r.power_ratio == Approx(r.gain * sim_span / meas_span).epsilon(1e-12));
}

TEST_CASE("compare: a dropped first edge leaves its layer out", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    RunLikeSpec ms = measured_spec(10000);
    ms.drop_edges = {0};
    CompareResult r = compare_traces(run_like_trace(ms), sim, "meas", "sim");
    REQUIRE(r.missing_edges.size() == 1);
    CHECK(r.missing_edges[0].edge == 0);
    CHECK(r.missing_edges[0].ends == -1);
    CHECK(r.missing_edges[0].starts == 0);
    REQUIRE(r.layers.size() == 8);
    CHECK(r.layers[0].name == "pool1");
    CHECK(std::fabs(r.offset_s - 3.7e-3) <= 1.00352e-4);
}

TEST_CASE("compare: without DI1, cross-correlation recovers the offset", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    for (uint32_t rate : {10000u, 1000u, 64000u}) {
        INFO("measured at " << rate << " Sps");
        RunLikeSpec ms = measured_spec(rate);
        ms.layer_pad = false;
        ms.frame_pad = false;
        Trace meas = run_like_trace(ms);
        CompareResult r = compare_traces(meas, sim, "meas", "sim");
        CHECK(r.method == "xcorr");
        REQUIRE(r.xcorr);
        CHECK(r.xcorr->correlation > 0.99);
        CHECK(std::fabs(r.offset_s - 3.7e-3) <= meas.info.sample_period_s());
        CHECK(r.gain == Approx(1.08).epsilon(0.01));
        REQUIRE(r.layers.size() == 9);
        CHECK_FALSE(r.layers[0].meas_duration_s);
        CHECK(r.missing_edges.empty());
    }
}

TEST_CASE("compare: no common domain is an error naming both files and what each has", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec()), meas = run_like_trace(measured_spec(1000));
    remove_domain(sim, 2);  // simulated: fc only
    remove_domain(meas, 1); // measured: cl only
    CHECK_THROWS_WITH(
        compare_traces(meas, sim, "meas.rld", "sim.rld"),
        Catch::Contains("meas.rld and sim.rld: no domain in common: meas.rld has cl (power); sim.rld "
                        "has fc (power)"));
    // One domain in common: compared alone.
    Trace both = run_like_trace(measured_spec(1000));
    CompareResult r = compare_traces(both, sim, "m", "s");
    CHECK(r.domains == std::vector<std::string>{"fc"});
    CHECK(r.gain == Approx(1.08).epsilon(0.01));
}

TEST_CASE("compare: without voltages the merged currents are compared", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec()), meas = run_like_trace(measured_spec(10000));
    for (Channel& ch : meas.info.channels)
        if (ch.name == "V1" || ch.name == "V2") ch.name[0] = 'U'; // no voltage: currents only
    CompareResult r = compare_traces(meas, sim, "meas", "sim");
    CHECK_FALSE(r.power);
    CHECK(r.gain == Approx(1.08).epsilon(0.01));
    // Charges: conv2 draws (5 mW / 1.2 V + 41 mW / 1.0 V) for 7.9 ms in the simulated trace.
    CHECK(r.layers[2].sim_energy_J == Approx((5e-3 / 1.2 + 41e-3) * 7.9e-3).epsilon(0.005));
}

TEST_CASE("compare: layers that do not match are an error", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    RunLikeSpec other = measured_spec(10000);
    other.names = {"a", "b", "c", "d", "e"};
    other.layer_ms = {9.0, 1.5, 12.0, 2.2, 6.0};
    other.fc_mW = {6, 7, 5, 8, 6};
    other.cl_mW = {22, 30, 41, 18, 35};
    CHECK_THROWS_WITH(
        compare_traces(run_like_trace(other), sim, "meas", "sim"),
        Catch::Contains("the layers do not match: sim marks 9 layers with 10 DI1 edges, meas has 6"));
    // Three edges dropped out of ten is more than a dropped edge explains.
    RunLikeSpec ms = measured_spec(10000);
    ms.drop_edges = {2, 5, 7};
    CHECK_THROWS_WITH(compare_traces(run_like_trace(ms), sim, "meas", "sim"),
                      Catch::Contains("leaves 3 of the simulated edges without a partner (at most 2"));
}

TEST_CASE("compare: the overlay plot shows both traces in simulated time", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    RunLikeSpec ms = measured_spec(1000);
    Trace meas = run_like_trace(ms);
    CompareResult r = compare_traces(meas, sim, "meas", "sim");
    PlotOptions o;
    o.main_name = "simulated";
    o.overlay_name = "measured";
    std::string svg = compare_overlay_svg(meas, sim, r, o);
    CHECK(svg.find("data-name=\"conv2\"") != std::string::npos);
    CHECK(svg.find("(measured)") != std::string::npos);
    CHECK(svg.find("stroke-dasharray") != std::string::npos);
}

TEST_CASE("compare: a trace against itself matches in every layer, at every rate, DI1 high in sample 0",
          "[trace][compare]") {
    for (uint32_t rate : {1000u, 4000u, 16000u, 64000u}) {
        for (double lead_ms : {0.8, 0.0}) { // 0: DI1 already high in sample 0
            INFO(rate << " Sps, first edge at " << lead_ms << " ms");
            RunLikeSpec s = simulated_spec();
            s.rate_Hz = rate;
            s.lead_ms = lead_ms;
            s.tail_ms = 3;                                              // the last edge has samples after it
            s.layer_ms = {4.1, 0.3, 7.9, 3.3, 0.4, 0.2, 6.4, 3.7, 4.9}; // three layers under 0.5 ms
            Trace t = run_like_trace(s);
            CompareResult r = compare_traces(t, t, "a", "a");
            CHECK(r.offset_s == Approx(0).margin(1e-12));
            CHECK(r.gain == Approx(1.0).epsilon(1e-12));
            CHECK(r.missing_edges.empty());
            CHECK(r.warnings.empty());
            // Every layer is either a row that matches exactly or named as one that cannot be resolved.
            std::vector<bool> seen(9, false);
            for (const auto& row : r.layers) {
                INFO(row.name);
                CHECK(*row.meas_duration_s == Approx(row.sim_duration_s).epsilon(1e-9));
                CHECK(row.meas_energy_J == Approx(row.sim_energy_J).epsilon(1e-9));
                for (size_t l : row.sim_layers)
                    seen[l] = true;
            }
            for (const auto& u : r.unresolved)
                seen[u.layer] = true;
            for (size_t l = 0; l < 9; ++l) {
                INFO("layer " << l);
                CHECK(seen[l]);
            }
            CHECK(r.layers.front().sim_layers.front() == 0); // the first layer is there
            if (rate >= 16000) {                             // every layer longer than a sample
                CHECK(r.layers.size() == 9);
                CHECK(r.unresolved.empty());
            }
        }
    }
}

TEST_CASE("compare: layers shorter than a sample are named as unresolved, never reported",
          "[trace][compare]") {
    RunLikeSpec s = simulated_spec();
    s.layer_ms = {4.1, 0.3, 7.9, 3.3, 0.4, 0.2, 6.4, 3.7, 4.9};
    Trace sim = run_like_trace(s); // 64 kSps: every layer resolved
    RunLikeSpec ms = measured_spec(1000);
    ms.layer_ms = s.layer_ms;
    CompareResult r = compare_traces(run_like_trace(ms), sim, "meas", "sim");
    std::vector<std::string> names;
    for (const auto& u : r.unresolved)
        names.push_back(u.name);
    CHECK(names == std::vector<std::string>{"pool1", "conv4", "add5"});
    for (const auto& row : r.layers) {
        INFO(row.name);
        CHECK(row.name != "pool1");
        CHECK(row.name != "conv4");
        CHECK(row.name != "add5");
    }
    CHECK(r.gain == Approx(1.08).epsilon(0.02));
}

TEST_CASE("compare: a measurement marked by level (DI1 high during each layer) against toggles",
          "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    for (uint32_t rate : {10000u, 64000u}) {
        INFO(rate << " Sps");
        RunLikeSpec ms = measured_spec(rate);
        ms.level = true;
        ms.level_gap_ms = 2000.0 / rate; // two samples low between layers
        Trace meas = run_like_trace(ms);
        CompareOptions o;
        o.markers = MarkerConvention::Level;
        CompareResult r = compare_traces(meas, sim, "meas", "sim", o);
        CHECK(r.meas_markers == "level");
        CHECK(r.sim_markers == "toggle");
        CHECK(r.method == "di1");
        CHECK(r.missing_edges.empty());
        REQUIRE(r.layers.size() == 9);
        CHECK(std::fabs(r.offset_s - 3.7e-3) <= 3 * meas.info.sample_period_s());
        CHECK(r.gain == Approx(1.08).epsilon(0.01));
        for (const auto& row : r.layers) {
            INFO(row.name);
            CHECK(std::fabs(*row.meas_duration_s - row.sim_duration_s) <= 4 * meas.info.sample_period_s());
        }
    }
}

TEST_CASE("compare: every measured frame against a one-frame simulation, mean and sd per layer",
          "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec(1));
    RunLikeSpec ms = measured_spec(10000, 5);
    ms.drop_edges = {23}; // frame 2's edge 3
    Trace meas = run_like_trace(ms);
    CompareResult r = compare_traces(meas, sim, "meas", "sim");
    CHECK(r.sim_frames == 1);
    CHECK(r.meas_frames == 5);
    REQUIRE(r.comparisons.size() == 5);
    for (const auto& c : r.comparisons)
        CHECK(c.gain == Approx(1.08).epsilon(0.01));
    CHECK(r.comparisons[1].offset_s - r.comparisons[0].offset_s ==
          Approx(41.0e-3 + 1.5e-3).margin(2 * meas.info.sample_period_s()));
    REQUIRE(r.missing_edges.size() == 1);
    CHECK(r.missing_edges[0].frame == 2);
    CHECK(r.missing_edges[0].edge == 3);
    // The edge frame 2 lacks merges conv2 and conv3 in every comparison: 8 rows, each with 5 values.
    REQUIRE(r.layers.size() == 8);
    CHECK(r.layers[2].name == "conv2+conv3");
    for (const auto& row : r.layers) {
        INFO(row.name);
        REQUIRE(row.frames.size() == 5);
        REQUIRE(row.meas_energy_sd_J);
        CHECK(*row.meas_energy_sd_J < 0.02 * row.meas_energy_J);
        CHECK(row.meas_energy_J / row.sim_energy_J == Approx(1.08).epsilon(0.02));
    }
    CHECK(r.gain == Approx(1.08).epsilon(0.01));
}

TEST_CASE("compare: more measured edges than paired, without DI2, is said", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec(1));
    RunLikeSpec ms = measured_spec(10000, 3);
    ms.frame_pad = false;
    CompareResult r = compare_traces(run_like_trace(ms), sim, "meas", "sim");
    bool said = false;
    for (const auto& n : r.notes)
        said = said || n.find("it may hold more inferences") != std::string::npos;
    CHECK(said);
}

TEST_CASE("compare: implausible comparisons warn (gain, supplies, no common structure)", "[trace][compare]") {
    Trace sim = run_like_trace(simulated_spec());
    RunLikeSpec ms = measured_spec(10000);
    ms.gain = 0.3;
    ms.fc_vdd_V = 1.0;
    CompareResult r = compare_traces(run_like_trace(ms), sim, "meas", "sim");
    REQUIRE(r.warnings.size() == 2);
    CHECK_THAT(r.warnings[0], Catch::Contains("gain 0.29") && Catch::Contains("factor of 2"));
    CHECK_THAT(r.warnings[1], Catch::Contains("supply of fc (V1): 1 V in meas, 1.2 V in sim"));
    // Noise without DI1 against the run: the cross-correlation finds no structure.
    RunLikeSpec noise = measured_spec(1000);
    noise.layer_pad = noise.frame_pad = false;
    noise.layer_ms = std::vector<double>(9, 5.0);
    noise.cl_mW = std::vector<double>(9, 20.0);
    noise.fc_mW = std::vector<double>(9, 6.0);
    noise.idle_fc_mW = 6, noise.idle_cl_mW = 20; // flat: nothing but the noise
    noise.noise = 0.3;
    noise.tail_ms = 400;
    CompareResult x = compare_traces(run_like_trace(noise), sim, "noise", "sim");
    CHECK(x.method == "xcorr");
    bool structure = false;
    for (const auto& w : x.warnings)
        structure = structure || w.find("no common structure") != std::string::npos;
    CHECK(structure);
    // A matching trace does not warn.
    CHECK(compare_traces(run_like_trace(measured_spec(10000)), sim, "meas", "sim").warnings.empty());
}

TEST_CASE("compare: traces too short to align are an error, never a correlation out of range",
          "[trace][compare]") {
    RunLikeSpec s = simulated_spec();
    s.layer_pad = s.frame_pad = false;
    s.rate_Hz = 100;
    s.layer_ms = {4, 4};
    s.names = {"a", "b"};
    s.fc_mW = {5, 6};
    s.cl_mW = {20, 30};
    s.lead_ms = 5, s.tail_ms = 5;
    Trace t = run_like_trace(s); // 2 samples at 100 Sps
    REQUIRE(t.rows() >= 1);
    CHECK_THROWS_WITH(compare_traces(t, t, "a", "b"), Catch::Contains("too short to align"));
}

TEST_CASE("compare: a simulation whose every layer is shorter than a sample is an error that says so",
          "[trace][compare]") {
    RunLikeSpec s = simulated_spec();
    s.rate_Hz = 10; // 100.35 ms a sample: the whole inference in one
    s.lead_ms = 1, s.tail_ms = 300;
    Trace t = run_like_trace(s);
    CHECK_THROWS_WITH(
        compare_traces(t, t, "a", "b"),
        Catch::Contains("b: none of its 9 layers can be resolved: each is shorter than one sample"));
}
