// L1 tiling with DORY's rules: footprints of DORY's own tiles (workload.md A.6) under our memory model, the
// tiles we choose where they agree with DORY, border tiles, single tiles, and the budget.
#include <catch2/catch.hpp>

#include "kernels/net/family.h"
#include "kernels/plan/dory_tiles.h"
#include "kernels/plan/l1_tiling.h"
#include "tests/support/test_machine.h"

using namespace gap8;

namespace {

plan::PlannerLimits limits() {
    const Gap8Params params = test::default_params(); // configs/gap8.yaml: 512 KiB L2, 64 KiB L1, 8 cores
    return plan::planner_limits(params);
}

const net::Network& v3() {
    static const net::Network n = net::build_network({net::Block::ResBlock, 1.0, true});
    return n;
}

} // namespace

TEST_CASE("the L1 budget is L1 minus DORY's stacks", "[plan]") {
    const plan::PlannerLimits l = limits();
    CHECK(l.l1_bytes == 65536);
    CHECK(l.cores == 8);
    CHECK(l.l1_budget_bytes() == 65536 - 3500 - 7 * 3400);
    plan::PlannerLimits o = l;
    o.l1_budget_override_bytes = 36700;
    CHECK(o.l1_budget_bytes() == 36700);
}

TEST_CASE("DORY's generated tiles have, in our model, the L1 layout DORY generated", "[plan]") {
    // footprint = DORY's im2col offset (2 x (x + y + W + k/lambda) + 40) + the im2col buffers
    struct Row {
        int layer, c, h, w;
        int64_t footprint;
        int x_h, x_w, last_x_h, last_x_w;
    };
    const Row rows[] = {
        {0, 32, 16, 28, 35466 + 2 * 8 * 25, 35, 59, 10, 34},
        {1, 31, 11, 11, 37550, 22, 22, 12, 12},
        {2, 32, 8, 4, 31336 + 2 * 8 * 9 * 32, 17, 9, 3, 3},
        {3, 32, 8, 10, 32296 + 4608, 10, 12, 2, 6},
        {4, 32, 8, 14, 36200 + 2 * 8 * 32, 15, 27, 2, 22},
        {5, 32, 14, 14, 2 * 3 * 6272 + 40, 14, 14, 11, 11},
        {7, 16, 8, 4, 27688 + 9216, 10, 6, 6, 2},
        {10, 8, 7, 4, 24936 + 9216, 13, 9, 13, 6},
        {11, 4, 7, 2, 16664 + 18432, 7, 4, 7, 2},
    };
    for (const Row& r : rows) {
        const plan::L1Tiling t = plan::evaluate_tiling(v3().layers[size_t(r.layer)], limits(), r.c, r.h, r.w);
        INFO("layer " << r.layer);
        CHECK(t.footprint_bytes == r.footprint);
        CHECK(t.tile.h_in == r.x_h);
        CHECK(t.tile.w_in == r.x_w);
        CHECK(t.last.h_in == r.last_x_h);
        CHECK(t.last.w_in == r.last_x_w);
        CHECK(t.fits);
    }
    // single tiles: no double buffering (DORY's early exit), e.g. ConvBNRelu8 = 33,928 + im2col 512
    CHECK(plan::tile_layer(v3().layers[8], limits()).footprint_bytes == 33928 + 512);
    CHECK(plan::tile_layer(v3().layers[8], limits()).single_tile);
    CHECK(plan::tile_layer(v3().layers[14], limits()).footprint_bytes == 18864);
}

TEST_CASE("the tiles we choose where DORY's rules and ours agree", "[plan]") {
    struct Row {
        int layer, tiles_n, tiles_h, tiles_w, c, h, w;
    };
    const Row rows[] = {{3, 1, 4, 3, 32, 8, 10}, {4, 1, 4, 2, 32, 8, 14}, {7, 4, 2, 4, 16, 8, 4},
                        {10, 16, 1, 2, 8, 7, 4}, {11, 32, 1, 4, 4, 7, 2}, {12, 1, 1, 1, 128, 7, 7}};
    for (const Row& r : rows) {
        const plan::L1Tiling t = plan::tile_layer(v3().layers[size_t(r.layer)], limits());
        INFO("layer " << r.layer);
        CHECK(t.tiles_n == r.tiles_n);
        CHECK(t.tiles_h == r.tiles_h);
        CHECK(t.tiles_w == r.tiles_w);
        CHECK(t.tile.n_out == r.c);
        CHECK(t.tile.h_out == r.h);
        CHECK(t.tile.w_out == r.w);
    }
    // ConvBNRelu3's border tiles: 25 = 3 x 8 + 1 rows, 25 = 2 x 10 + 5 columns
    const plan::L1Tiling t3 = plan::tile_layer(v3().layers[3], limits());
    CHECK(t3.last.h_out == 1);
    CHECK(t3.last.w_out == 5);
}

TEST_CASE("every layer of every variant gets a tiling that fits the budget", "[plan]") {
    std::vector<net::Variant> variants = net::resblock_family();
    variants.push_back({net::Block::Depthwise, 0.125, false});
    for (const net::Variant& v : variants) {
        const net::Network n = net::build_network(v);
        for (const net::Layer& l : n.layers) {
            const plan::L1Tiling t = plan::tile_layer(l, limits());
            INFO(n.id << " " << l.name);
            CHECK(t.fits);
            CHECK(t.footprint_bytes <= limits().l1_budget_bytes());
            CHECK(int64_t(t.tiles_n - 1) * t.tile.n_out + t.last.n_out == l.out.c);
            CHECK(int64_t(t.tiles_h - 1) * t.tile.h_out + t.last.h_out == l.out.h);
            CHECK(int64_t(t.tiles_w - 1) * t.tile.w_out + t.last.w_out == l.out.w);
        }
    }
}

TEST_CASE("comparison with DORY's tiles: Tiny-PULP-Dronet v3 single tiles all agree", "[plan]") {
    const net::Network tiny = net::build_network({net::Block::Depthwise, 0.125, false});
    const std::vector<plan::TileComparison> c = plan::compare_with_dory(plan::plan_network(tiny, limits()));
    REQUIRE(c.size() == 15);
    for (size_t i = 2; i < c.size(); ++i) {
        INFO(c[i].dory_name);
        CHECK(c[i].same);
        CHECK(c[i].ours.single_tile);
    }
    const std::vector<plan::TileComparison> cv3 = plan::compare_with_dory(plan::plan_network(v3(), limits()));
    REQUIRE(cv3.size() == 15);
    for (const plan::TileComparison& x : cv3)
        if (!x.same) CHECK_FALSE(x.why.empty());
}

TEST_CASE("the legacy objective weighting picks DORY's tile for ConvBNRelu6, the current one does not",
          "[plan]") {
    plan::PlannerLimits legacy = limits();
    legacy.objective = plan::TilerObjective::Legacy;
    const plan::L1Tiling cur = plan::tile_layer(v3().layers[6], limits());
    const plan::L1Tiling old = plan::tile_layer(v3().layers[6], legacy);
    CHECK(cur.tile.n_out == 40); // 100,000 per channel outweighs the 4-channel rule's border terms
    CHECK(old.tiles_n == 2);
    CHECK(old.tile.n_out == 32);
    CHECK(old.tile.h_out == 8);
    CHECK(old.tile.w_out == 4);
}

TEST_CASE("the planner takes L1 and the cores from the configuration", "[plan]") {
    const plan::PlannerLimits d = limits();
    CHECK(d.l1_bytes == 65536);
    CHECK(d.cores == 8);
    CHECK(d.l1_budget_bytes() == 65536 - 3500 - 7 * 3400); // DORY's stacks (workload.md C.1)
    const plan::PlannerLimits l =
        plan::planner_limits(test::default_params({"cluster.tcdm.size_bytes=0x8000", "cluster.cores=4"}));
    CHECK(l.l1_bytes == 0x8000);
    CHECK(l.cores == 4);
    CHECK(l.l1_budget_bytes() == 0x8000 - 3500 - 3 * 3400);
}
