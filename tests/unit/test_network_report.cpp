// The report of `gap8sim run` on a NetworkRunResult built by hand: every derived number (MAC/cycle, us at
// the clocks, the im2col and matmul shares, the per-core percentages, the output conversions) checked
// against values worked out here from the raw counts.
#include <catch2/catch.hpp>

#include <sstream>

#include "sim/session/network_report.h"

using namespace gap8;
using gap8::session::ReportOptions;

namespace {

/// Two layers on 2 cores at FC 50 / cluster 100 MHz: a 3x3 convolution (18432 MACs in 4608 cycles, 4
/// MAC/cycle) and a max-pool (no MACs, no im2col or matmul code).
run::NetworkRunResult two_layer_result() {
    run::NetworkRunResult r;
    r.net.id = "test-2layer";
    r.net.variant = {net::Block::ResBlock, 0.125, false};
    net::Layer conv;
    conv.name = "first_conv";
    conv.dory_name = "ConvBNRelu0";
    conv.op = net::Op::Conv;
    conv.in = {8, 8, 4};
    conv.out = {8, 8, 8};
    conv.win = gap8::net::Window::square(3, 1, 1);
    net::Layer pool;
    pool.name = "pool";
    pool.dory_name = "Pooling1";
    pool.op = net::Op::MaxPool;
    pool.in = {8, 8, 8};
    pool.out = {4, 4, 8};
    pool.win = gap8::net::Window::square(2, 2, 0);
    r.net.layers = {conv, pool};
    r.params_source = "synthetic seed 1";
    r.input_name = "synthetic";
    r.cores = 2;
    r.fc_clock = ClockDomain("soc", 50000000);
    r.cl_clock = ClockDomain("cluster", 100000000);
    r.fc_vdd_v = 1.0;
    r.cl_vdd_v = 1.05;
    r.l1_budget_bytes = 36700;
    r.setup_ps = 123'456'789;  // 123.457 us
    r.offload_ps = 5'000'000;  // 5 us
    r.end_ps = 200'000'000;    // 0.2 ms
    r.fc_cycles_total = 10000; // 200 us at 50 MHz

    run::FrameResult f;
    run::LayerStats l0;
    l0.index = 0;
    l0.name = "first_conv";
    l0.dory_name = "ConvBNRelu0";
    l0.kernel = "pulp_nn_conv_Ho_parallel";
    l0.tiles = 4;
    l0.macs = 18432;
    l0.start_ps = 0;
    l0.end_ps = 46'080'000; // 4608 cycles at 100 MHz = 46.08 us
    l0.cluster_cycles = 4608;
    l0.fc_cycles = 2304;
    l0.fc_awake_cycles = 120;
    l0.im2col_cycles = 1152; // of 2 x 4608 core-cycles: 12.5 %
    l0.matmul_cycles = 6912; // 75.0 %
    l0.dma_in_bytes = 1024;
    l0.dma_out_bytes = 512;
    l0.dma_wait_cycles = 300;
    l0.l3_bytes = 160;
    l0.l3_wait_cycles = 10;
    l0.soc_busy_cycles = 576; // of 2304 FC cycles: 25.0 %
    l0.dma_queue_wait_cycles = 77;
    l0.cores = {{3000, 1000, 608}, {2304, 2304, 0}};  // 65.1/21.7/13.2 %, 50/50/0 %
    l0.energy = {.fc_J = 2.304e-8, .cl_J = 4.608e-7}; // over 46.08 us: 0.50 mW and 10.00 mW
    run::LayerStats l1;
    l1.index = 1;
    l1.name = "pool";
    l1.dory_name = "Pooling1";
    l1.kernel = "pulp_nn_maxpool";
    l1.tiles = 1;
    l1.start_ps = 50'000'000;
    l1.end_ps = 60'000'000; // 1000 cycles, 10 us
    l1.cluster_cycles = 1000;
    l1.fc_cycles = 500;
    l1.dma_in_bytes = 512;
    l1.dma_out_bytes = 128;
    l1.dma_wait_cycles = 40;
    l1.soc_busy_cycles = 25; // of 500: 5.0 %; the sum row 601 / 2804 = 21.4 %
    l1.cores = {{500, 250, 250}, {0, 0, 1000}};
    l1.energy = {.fc_J = 1e-8, .cl_J = 5e-8}; // over 10 us: 1.00 mW and 5.00 mW
    f.layers = {l0, l1};
    f.outputs[0] = 1000; // steering 0.6
    f.outputs[1] = -500; // sigmoid(-0.3) = 0.425557...
    f.start_ps = 0;
    f.end_ps = 60'000'000; // 6000 cycles: 0.06 ms, 16666.7 fps; 392 cycles between the layers
    f.cluster_cycles = 6000;
    f.fc_cycles = 3000;
    f.energy = {.fc_J = 3.304e-8, .cl_J = 5.108e-7}; // the layers': over 60 us 0.55 + 8.51 mW
    r.frames = {f};
    return r;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        out.push_back(l);
    return out;
}

bool has_line(const std::string& text, const std::string& line) {
    for (const std::string& l : lines(text))
        if (l == line) return true;
    return false;
}

} // namespace

TEST_CASE("network report: the output conversions use NEMO_QUANTUM 0.0006", "[run_report]") {
    CHECK(session::steering(1000) == Approx(0.6));
    CHECK(session::steering(-250) == Approx(-0.15));
    CHECK(session::collision_probability(0) == Approx(0.5));
    CHECK(session::collision_probability(-500) == Approx(1.0 / (1.0 + std::exp(0.3))));
    CHECK(session::collision_probability(5000) == Approx(1.0 / (1.0 + std::exp(-3.0))));
}

TEST_CASE("network report: the per-layer table of a two-layer result", "[run_report]") {
    const run::NetworkRunResult r = two_layer_result();
    const std::string text = session::layer_tables_text(r, r.frames.front());
    INFO(text);
    // MAC/cyc 18432 / 4608 = 4.00; im2col 1152 / (4608 x 2) = 12.5 %, matmul 6912 / 9216 = 75.0 %; 46.08 us.
    // The pool has no MACs and ran neither code: "-". The sum row: 18432 / 5608 = 3.29 MAC/cycle,
    // im2col 1152 / 11216 = 10.3 %, matmul 6912 / 11216 = 61.6 %, 56.08 us.
    // Power: 2.304e-8 J / 46.08 us = 0.50 mW, 4.608e-7 J / 46.08 us = 10.00 mW, 0.48384 uJ; the pool 1.00 and
    // 5.00 mW, 0.06 uJ; the sum 3.304e-8 J / 56.08 us = 0.59 mW, 5.108e-7 J / 56.08 us = 9.11 mW, 0.54384 uJ.
    CHECK(has_line(text,
                   "# layer      dory        kernel           tiles  MACs cycles time_us MAC/cyc im2col% "
                   "matmul% dma_in dma_out dma_wait soc% l3_bytes l3_wait fc_mW cl_mW energy_uJ"));
    CHECK(has_line(text,
                   "0 first_conv ConvBNRelu0 conv_Ho_parallel     4 18432   4608   46.08    4.00    12.5    "
                   "75.0   1024     512      300 25.0      160      10  0.50 10.00     0.484"));
    CHECK(has_line(
        text, "1 pool       Pooling1    maxpool              1     0   1000   10.00       -       -       "
              "-    512     128       40  5.0        0       0  1.00  5.00     0.060"));
    CHECK(has_line(
        text, "  all layers" + std::string(36, ' ') +
                  "18432   5608   56.08    3.29    10.3    61.6   1536     640      340 21.4      160      "
                  "10  0.59  9.11     0.544"));
    // Per core, % of the layer's cycles: 3000/4608 = 65.1, 1000/4608 = 21.7, 608/4608 = 13.2; the sum row
    // 3500/5608 = 62.4, 1250/5608 = 22.3, 858/5608 = 15.3 and 2304/5608 = 41.1 (twice), 1000/5608 = 17.8.
    CHECK(has_line(text, "# layer      fc_awake    core0    core1"));
    CHECK(has_line(text, "0 first_conv      120 65/22/13  50/50/0"));
    CHECK(has_line(text, "1 pool              0 50/25/25  0/0/100"));
    CHECK(has_line(text, "  all layers      120 62/22/15 41/41/18"));
}

TEST_CASE("network report: header, totals, outputs and phases of a two-layer result", "[run_report]") {
    const run::NetworkRunResult r = two_layer_result();
    ReportOptions o;
    const std::string text = session::network_report_text(r, o);
    INFO(text);
    CHECK(lines(text).front() == "network  test-2layer: 2 layers, 18432 MACs");
    CHECK(has_line(text, "params   synthetic seed 1"));
    CHECK(has_line(text, "input    synthetic"));
    CHECK(has_line(text, "tiles    planner, L1 budget 36700 B"));
    CHECK(has_line(text, "clocks   FC 50 MHz, cluster 100 MHz; 2 cluster cores"));
    CHECK(has_line(text, "supply   FC 1.00 V, cluster 1.05 V"));
    // 6000 cycles over 60 us: 0.0600 ms, 1e12 / 6e7 ps = 16666.7 fps; 18432 / 6000 = 3.07 MAC/cycle of the
    // 2 x 4 = 8 MAC/cycle peak: 38.4 %; the layers take 5608 cycles, 392 are between them.
    CHECK(has_line(text,
                   "inference: 6000 cluster cycles, 0.0600 ms at 100 MHz, 16666.7 fps (the first layer's "
                   "start marker to the last layer's end; FC 3000 cycles)"));
    CHECK(has_line(text,
                   "  18432 MACs, 3.07 MAC/cycle: 38.4 % of the 8 MAC/cycle peak (2 cores x 4-way int8 dot "
                   "products)"));
    CHECK(has_line(text, "  in the layers 5608 cycles, between them (bookkeeping, barriers) 392"));
    // 1000 x 0.0006 = 0.6; sigmoid(-500 x 0.0006) = 1 / (1 + e^0.3) = 0.4256.
    CHECK(has_line(text, "outputs: steering 1000 raw x 0.0006 = 0.6000; collision -500 raw, probability "
                         "sigmoid(-500 x 0.0006) = 0.4256"));
    CHECK(has_line(text, "  (synthetic weights: the outputs have no meaning)"));
    CHECK(has_line(text,
                   "outside the inference: set-up (boot, network set-up) 123.457 us, offload (the first "
                   "offload to the first layer's start marker) 5.000 us"));
    CHECK(has_line(text, "whole run: 0.2000 ms, 10000 FC cycles, 0 instructions, ended: exited"));
    CHECK(text.find("check ") == std::string::npos); // no --check, no check line

    o.synthetic_params = false;
    CHECK(session::network_report_text(r, o).find("no meaning") == std::string::npos);
}

TEST_CASE("network report: several frames get a row each and the average", "[run_report]") {
    run::NetworkRunResult r = two_layer_result();
    run::FrameResult second = r.frames.front();
    second.start_ps = 100'000'000;
    second.end_ps = 140'000'000; // 40 us: 25000 fps
    second.cluster_cycles = 4000;
    second.outputs[0] = -250;
    second.outputs[1] = 5000;
    r.frames.push_back(second);
    const std::string text = session::network_report_text(r, {});
    INFO(text);
    CHECK(has_line(text, "frame 1 of 2 (every frame's layers are in --json)"));
    // Power: frame 1's energy over 60 us (0.55 + 8.51 mW), frame 2's (the same energy) over 40 us (0.83 +
    // 12.77 mW); the average row: both over 100 us, and 0.54384 uJ per inference.
    CHECK(has_line(
        text, "frame   cycles time_ms     fps MAC/cyc steering_raw collision_raw steering collision_prob "
              "fc_mW cl_mW energy_uJ"));
    CHECK(has_line(
        text, "1         6000  0.0600 16666.7    3.07         1000          -500   0.6000         0.4256  "
              "0.55  8.51     0.544"));
    // -250 x 0.0006 = -0.15; sigmoid(3) = 0.9526; 18432 / 4000 = 4.61.
    CHECK(has_line(
        text, "2         4000  0.0400 25000.0    4.61         -250          5000  -0.1500         0.9526  "
              "0.83 12.77     0.544"));
    // (6000 + 4000) / 2 cycles, (60 + 40) / 2 us, 2 frames in 100 us = 20000 fps, 36864 / 10000 MAC/cycle.
    // Both frames' energy over 100 us: 6.608e-8 J = 0.66 mW, 1.0216e-6 J = 10.22 mW; 0.54384 uJ each.
    CHECK(has_line(text, "average 5000.0  0.0500 20000.0    3.69" + std::string(51, ' ') +
                             "  0.66 10.22     0.544"));
}

TEST_CASE("network report: the --check line", "[run_report]") {
    run::NetworkRunResult r = two_layer_result();
    CHECK(session::check_line(r, run::Check::None).empty());
    r.checked = true;
    CHECK(session::check_line(r, run::Check::Outputs) == "check outputs: the two outputs match ref::infer");
    CHECK(session::check_line(r, run::Check::Layers) == "check layers: every layer's output matches ref::infer");
    r.checked = false;
    r.mismatch = run::Mismatch{1, "pool", 2, 3, 7, 12, 13};
    CHECK(session::check_line(r, run::Check::Layers) ==
          "check layers: MISMATCH in layer 1 pool: first differing element (h 2, w 3, c 7) is 12 on the "
          "simulated GAP8, ref::infer gives 13");
    r.mismatch = run::Mismatch{-1, "fc", 0, 0, 1, -4, 9};
    CHECK(session::check_line(r, run::Check::Outputs) ==
          "check outputs: MISMATCH in the outputs (fc): first differing element (h 0, w 0, c 1) is -4 on the "
          "simulated GAP8, ref::infer gives 9");
    r.mismatch.reset();
    CHECK(session::check_line(r, run::Check::Outputs) == "check outputs: not done (the run ended early)");
}

TEST_CASE("network report: the JSON document of a two-layer result", "[run_report]") {
    run::NetworkRunResult r = two_layer_result();
    r.checked = true;
    ReportOptions o;
    o.check = run::Check::Outputs;
    o.status = 0;
    const nlohmann::ordered_json j = session::network_report_json(r, o);
    INFO(j.dump(2));
    CHECK(j["network"]["id"] == "test-2layer");
    CHECK(j["network"]["block"] == "resblock");
    CHECK(j["network"]["gamma"] == 0.125);
    CHECK(j["network"]["bypass"] == false);
    CHECK(j["network"]["layers"] == 2);
    CHECK(j["network"]["macs"] == 18432);
    CHECK(j["params"] == "synthetic seed 1");
    CHECK(j["synthetic_params"] == true);
    CHECK(j["input"] == "synthetic");
    CHECK(j["tiles"] == "planner");
    CHECK(j["l1_budget_bytes"] == 36700);
    CHECK(j["cores"] == 2);
    CHECK(j["fc_mhz"] == 50.0);
    CHECK(j["cl_mhz"] == 100.0);
    CHECK(j["vdd_v"]["fc"] == 1.0);
    CHECK(j["vdd_v"]["cluster"] == 1.05);
    CHECK(j["quantum"] == 0.0006);
    CHECK(j["peak_mac_per_cycle"] == 8);
    CHECK(j["setup_ps"] == 123456789);
    CHECK(j["offload_ps"] == 5000000);
    CHECK(j["end_ps"] == 200000000);
    CHECK(j["fc_cycles_total"] == 10000);
    CHECK(j["end"] == "exited");
    CHECK(j["status"] == 0);
    REQUIRE(j["frames"].size() == 1);
    const auto& f = j["frames"][0];
    CHECK(f["cluster_cycles"] == 6000);
    CHECK(f["fc_cycles"] == 3000);
    CHECK(f["layer_cycles"] == 5608);
    CHECK(f["time_ms"].get<double>() == Approx(0.06));
    CHECK(f["fps"].get<double>() == Approx(1e12 / 6e7));
    CHECK(f["macs"] == 18432);
    CHECK(f["mac_per_cycle"].get<double>() == Approx(18432.0 / 6000));
    CHECK(f["outputs"]["steering_raw"] == 1000);
    CHECK(f["outputs"]["collision_raw"] == -500);
    CHECK(f["outputs"]["steering"].get<double>() == Approx(0.6));
    CHECK(f["outputs"]["collision_probability"].get<double>() == Approx(1.0 / (1.0 + std::exp(0.3))));
    REQUIRE(f["layers"].size() == 2);
    const auto& l = f["layers"][0];
    CHECK(l["name"] == "first_conv");
    CHECK(l["dory_name"] == "ConvBNRelu0");
    CHECK(l["kernel"] == "pulp_nn_conv_Ho_parallel");
    CHECK(l["tiles"] == 4);
    CHECK(l["macs"] == 18432);
    CHECK(l["start_ps"] == 0);
    CHECK(l["end_ps"] == 46080000);
    CHECK(l["time_us"].get<double>() == Approx(46.08));
    CHECK(l["cluster_cycles"] == 4608);
    CHECK(l["fc_cycles"] == 2304);
    CHECK(l["fc_awake_cycles"] == 120);
    CHECK(l["mac_per_cycle"].get<double>() == Approx(4.0));
    CHECK(l["im2col_cycles"] == 1152);
    CHECK(l["matmul_cycles"] == 6912);
    CHECK(l["im2col_share"].get<double>() == Approx(0.125));
    CHECK(l["matmul_share"].get<double>() == Approx(0.75));
    CHECK(l["dma_in_bytes"] == 1024);
    CHECK(l["dma_out_bytes"] == 512);
    CHECK(l["dma_wait_cycles"] == 300);
    CHECK(l["l3_bytes"] == 160);
    CHECK(l["l3_wait_cycles"] == 10);
    CHECK(l["soc_busy_cycles"] == 576);
    CHECK(l["dma_queue_wait_cycles"] == 77);
    REQUIRE(l["cores"].size() == 2);
    CHECK(l["cores"][0]["busy"] == 3000);
    CHECK(l["cores"][0]["stall"] == 1000);
    CHECK(l["cores"][0]["sleep"] == 608);
    CHECK(f["layers"][1]["mac_per_cycle"] == 0.0);
    CHECK(j["average"]["cluster_cycles"] == 6000.0);
    CHECK(j["check"]["kind"] == "outputs");
    CHECK(j["check"]["result"] == "match");
    CHECK(j["check"]["mismatch"].is_null());

    r.checked = false;
    r.mismatch = run::Mismatch{1, "pool", 2, 3, 7, 12, 13};
    o.check = run::Check::Layers;
    o.status = 1;
    const nlohmann::ordered_json m = session::network_report_json(r, o);
    CHECK(m["status"] == 1);
    CHECK(m["check"]["result"] == "mismatch");
    CHECK(m["check"]["mismatch"] == nlohmann::ordered_json({{"layer", 1},
                                                            {"name", "pool"},
                                                            {"h", 2},
                                                            {"w", 3},
                                                            {"c", 7},
                                                            {"simulated", 12},
                                                            {"expected", 13}}));
}
