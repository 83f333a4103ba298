// The JSON of `gap8sim plan` and `gap8sim infer`: every documented field is there, with its type.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>

#include "kernels/net/family.h"
#include "kernels/plan/plan_report.h"
#include "tests/support/test_machine.h"

using namespace gap8;
using nlohmann::ordered_json;

namespace {

void require_fields(const ordered_json& j, std::initializer_list<const char*> ints,
                    std::initializer_list<const char*> others = {}) {
    for (const char* f : ints) {
        INFO(f);
        REQUIRE(j.contains(f));
        CHECK(j[f].is_number_integer());
    }
    for (const char* f : others) {
        INFO(f);
        CHECK(j.contains(f));
    }
}

std::string run(const std::string& args) {
    const std::string exe = GAP8SIM_BINARY_DIR "/sim/gap8sim";
    std::string out;
    FILE* p = popen((exe + " " + args).c_str(), "r");
    REQUIRE(p);
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0)
        out.append(buf.data(), n);
    REQUIRE(pclose(p) == 0);
    return out;
}

} // namespace

TEST_CASE("plan JSON of one network", "[plan][json]") {
    const Gap8Params params = test::default_params(); // configs/gap8.yaml: 512 KiB L2, 64 KiB L1, 8 cores
    const ordered_json j = plan::plan_json(plan::plan_network(
        net::build_network({net::Block::ResBlock, 1.0, true}), plan::planner_limits(params)));
    CHECK(j["network"] == "resblock-g1.0-bypass");
    CHECK(j["gamma"] == 1.0);
    CHECK(j["bypass"] == true);
    require_fields(j["limits"], {"l2_bytes", "l1_bytes", "cores", "stack_core0_bytes", "stack_other_bytes",
                                 "tiler_reserved_bytes", "l1_budget_bytes"});
    REQUIRE(j["layers"].size() == 15);
    for (const ordered_json& l : j["layers"]) {
        require_fields(l,
                       {"index", "kernel", "stride", "pad", "groups", "macs", "weights_bytes",
                        "constants_bytes", "in_bytes", "out_bytes", "l2_live_dynamic_bytes",
                        "l2_live_dory_prefetch_bytes"},
                       {"name", "dory_name", "op", "in", "out", "inputs", "l1"});
        require_fields(l["l1"],
                       {"tiles", "tiles_c_out", "tiles_h", "tiles_w", "x_tile_bytes", "y_tile_bytes",
                        "weights_tile_bytes", "constants_tile_bytes", "im2col_bytes", "footprint_bytes",
                        "dory_objective"},
                       {"single_tile", "double_buffered", "fits", "tile", "last_tile"});
        require_fields(l["l1"]["tile"], {"h_out", "w_out", "c_out", "h_in", "w_in", "c_in"});
    }
    const ordered_json& t = j["totals"];
    require_fields(t, {"layers", "macs", "weights_bytes", "constants_bytes", "params_bytes", "bn_channels",
                       "l2_peak_incremental_bytes", "l2_peak_dynamic_bytes", "l2_peak_dynamic_layer",
                       "l2_peak_dory_prefetch_bytes", "l2_peak_dory_prefetch_layer",
                       "l1_peak_footprint_bytes", "l1_tiles"});
    CHECK(t["macs"] == 41103104);
    CHECK(t["weights_bytes"] == 319520);
    REQUIRE(j["dory_comparison"].size() == 15);
    for (const ordered_json& c : j["dory_comparison"])
        for (const char* f : {"layer", "dory_name", "same", "ours", "dory", "why"})
            CHECK(c.contains(f));
}

TEST_CASE("plan --all JSON: eight rows and the ratios", "[plan][json]") {
    std::vector<plan::NetworkPlan> plans;
    const Gap8Params params = test::default_params(); // configs/gap8.yaml: 512 KiB L2, 64 KiB L1, 8 cores
    for (const net::Variant& v : net::resblock_family())
        plans.push_back(plan::plan_network(net::build_network(v), plan::planner_limits(params)));
    const ordered_json j = plan::family_json(plans);
    REQUIRE(j["variants"].size() == 8);
    for (const ordered_json& r : j["variants"])
        require_fields(r,
                       {"layers", "macs", "weights_bytes", "constants_bytes", "bn_channels",
                        "l2_peak_incremental_bytes", "l2_peak_dynamic_bytes", "l2_peak_dory_prefetch_bytes",
                        "l1_peak_footprint_bytes", "l1_tiles"},
                       {"network", "block", "gamma", "bypass"});
    CHECK(j["ratios"]["numerator"] == "resblock-g1.0-bypass");
    CHECK(j["ratios"]["denominator"] == "resblock-g0.125-nobypass");
    CHECK(j["ratios"]["macs"].get<double>() == Approx(41103104.0 / 1496928.0));
    CHECK(j["ratios"]["weights_bytes"].get<double>() == Approx(319520.0 / 6276.0));
}

TEST_CASE("gap8sim plan and infer --json through the command line", "[plan][json][cli]") {
    if (!std::filesystem::exists(GAP8SIM_BINARY_DIR "/sim/gap8sim")) {
        WARN("SKIPPED: " GAP8SIM_BINARY_DIR "/sim/gap8sim not built");
        return;
    }
    const ordered_json p =
        ordered_json::parse(run("plan --gamma 0.25 --no-bypass --json -p memory.l2.size_bytes=0x40000"));
    CHECK(p["network"] == "resblock-g0.25-nobypass");
    CHECK(p["limits"]["l2_bytes"] == 0x40000);
    const ordered_json i = ordered_json::parse(run("infer --gamma 0.125 --no-bypass --json"));
    CHECK(i["network"] == "resblock-g0.125-nobypass");
    CHECK(i["weights"] == "synthetic, seed 1");
    CHECK(i["quantum"] == 0.0006);
    REQUIRE(i["frames"].size() == 1);
    const ordered_json& f = i["frames"][0];
    CHECK(f["input"] == "synthetic");
    CHECK(f["steering_raw"].is_number_integer());
    CHECK(f["collision_raw"].is_number_integer());
    CHECK(f["steering"].get<double>() == Approx(f["steering_raw"].get<int>() * 0.0006));
    const double prob = f["collision_probability"].get<double>();
    CHECK((prob >= 0 && prob <= 1));
    REQUIRE(f["layers"].size() == 9);
    for (const char* k : {"index", "name", "zero_share", "saturated_share"})
        CHECK(f["layers"][0].contains(k));
}

TEST_CASE("an L2 smaller than a peak is flagged in the text and the JSON, naming the layer", "[plan][json]") {
    plan::PlannerLimits limits = plan::planner_limits(test::default_params());
    const net::Network n = net::build_network({net::Block::ResBlock, 1.0, true});
    {
        const plan::NetworkPlan p =
            plan::plan_network(n, limits); // 512 KiB: only the incremental peak is over
        const ordered_json j = plan::plan_json(p);
        CHECK(j["totals"]["l2_fits_incremental"] == false);
        CHECK(j["totals"]["l2_fits_dynamic"] == true);
        CHECK(j["totals"]["l2_fits_dory_prefetch"] == true);
        CHECK(j["totals"]["l1_fits"] == true);
        for (const ordered_json& l : j["layers"])
            CHECK((l["l2_fits_dynamic"] == true && l["l2_fits_dory_prefetch"] == true));
        const std::string text = plan::plan_text(p);
        CHECK_THAT(text,
                   Catch::Matchers::Contains(
                       "incremental allocator:    882056 B  DOES NOT FIT in L2 (524288 B): 357768 B over\n"));
        CHECK_THAT(text, !Catch::Matchers::Contains(" B dynamic, ") &&
                             !Catch::Matchers::Contains("DORY's allocator"));
    }
    // 401,312 B (layer 0, DORY) fits; 409,728 B (layer 1, DORY) and 400,000 B (layer 1, dynamic) do not
    limits.l2_bytes = 401312;
    const plan::NetworkPlan p = plan::plan_network(n, limits);
    const ordered_json j = plan::plan_json(p);
    CHECK(j["layers"][0]["l2_fits_dory_prefetch"] == true);
    CHECK(j["layers"][1]["l2_fits_dynamic"] == true);
    CHECK(j["layers"][1]["l2_fits_dory_prefetch"] == false);
    CHECK(j["totals"]["l2_fits_dynamic"] == true);
    CHECK(j["totals"]["l2_fits_dory_prefetch"] == false);
    CHECK(j["totals"]["l2_peak_dory_prefetch_layer"] == 1);
    const std::string text = plan::plan_text(p);
    CHECK_THAT(text, Catch::Matchers::Contains(
                         "35880 DOES NOT FIT in L2 (401312 B) with DORY's allocator: 409728 B\n"));
    CHECK_THAT(text,
               Catch::Matchers::Contains("(during layer 1 pool; 80,000-B camera buffer, next layer's weights "
                                         "prefetched)  DOES NOT FIT in L2 (401312 B): 8416 B over\n"));
    CHECK_THAT(text, !Catch::Matchers::Contains("DOES NOT FIT in L1"));
    const ordered_json f = plan::family_json({p});
    CHECK(f["variants"][0]["l2_fits_dory_prefetch"] == false);
    CHECK_THAT(plan::family_text({p}),
               Catch::Matchers::Contains("resblock-g1.0-bypass: DOES NOT FIT in L2 (401312 B) with DORY's "
                                         "allocator: peak 409728 B during layer 1 pool"));
}
