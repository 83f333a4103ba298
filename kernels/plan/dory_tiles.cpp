#include "kernels/plan/dory_tiles.h"

#include <iterator>

#include <fmt/format.h>

namespace gap8::plan {

namespace {

// workload.md A.6, from the generated layer*.c of the pulp-dronet repository.
constexpr DoryTile kPulpDronetV3[] = {
    {"ConvBNRelu0", 1, 7, 4, 16, 28, 32, 35, 59, 1}, {"MaxPool1", 2, 5, 5, 11, 11, 31, 22, 22, 31},
    {"ConvBNRelu2", 1, 4, 7, 8, 4, 32, 17, 9, 32},   {"ConvBNRelu3", 1, 4, 3, 8, 10, 32, 10, 12, 32},
    {"ConvBNRelu4", 1, 4, 2, 8, 14, 32, 15, 27, 32}, {"AddRelu5", 1, 2, 2, 14, 14, 32, 14, 14, 32},
    {"ConvBNRelu6", 2, 2, 4, 8, 4, 32, 17, 9, 32},   {"ConvBNRelu7", 4, 2, 4, 8, 4, 16, 10, 6, 64},
    {"ConvBNRelu8", 1, 1, 1, 0, 0, 0, 0, 0, 0},      {"AddRelu9", 1, 1, 1, 0, 0, 0, 0, 0, 0},
    {"ConvBNRelu10", 16, 1, 2, 7, 4, 8, 13, 9, 64},  {"ConvBNRelu11", 32, 1, 4, 7, 2, 4, 7, 4, 128},
    {"ConvBNRelu12", 1, 1, 1, 0, 0, 0, 0, 0, 0},     {"AddRelu13", 1, 1, 1, 0, 0, 0, 0, 0, 0},
    {"MatMul14", 1, 1, 1, 0, 0, 0, 0, 0, 0},
};
constexpr DoryTile kTinyPulpDronetV3[] = {
    {"ConvBNRelu0", 1, 7, 2, 16, 98, 4, 35, 199, 1}, {"MaxPool1", 1, 3, 2, 21, 41, 4, 42, 82, 4},
    {"ConvDWBNRelu2", 1, 1, 1, 0, 0, 0, 0, 0, 0},    {"ConvBNRelu3", 1, 1, 1, 0, 0, 0, 0, 0, 0},
    {"ConvDWBNRelu4", 1, 1, 1, 0, 0, 0, 0, 0, 0},    {"ConvBNRelu5", 1, 1, 1, 0, 0, 0, 0, 0, 0},
    {"ConvDWBNRelu6", 1, 1, 1, 0, 0, 0, 0, 0, 0},    {"ConvBNRelu7", 1, 1, 1, 0, 0, 0, 0, 0, 0},
    {"ConvDWBNRelu8", 1, 1, 1, 0, 0, 0, 0, 0, 0},    {"ConvBNRelu9", 1, 1, 1, 0, 0, 0, 0, 0, 0},
    {"ConvDWBNRelu10", 1, 1, 1, 0, 0, 0, 0, 0, 0},   {"ConvBNRelu11", 1, 1, 1, 0, 0, 0, 0, 0, 0},
    {"ConvDWBNRelu12", 1, 1, 1, 0, 0, 0, 0, 0, 0},   {"ConvBNRelu13", 1, 1, 1, 0, 0, 0, 0, 0, 0},
    {"MatMul14", 1, 1, 1, 0, 0, 0, 0, 0, 0},
};

std::string tile_text(const TileDims& t) { return fmt::format("{}x{}x{}", t.h_out, t.w_out, t.n_out); }

/// Why DORY's choice can differ from the objective we maximise, by kind of layer.
const char* cause(const net::Layer& l) {
    if (l.op == net::Op::MaxPool || l.op == net::Op::Add)
        return "DORY tiles pools and adds with their own tilers, whose objective workload.md does not give "
               "(we "
               "use the conv objective)";
    return "the DORY version that generated the app weighted its heuristics otherwise (or its solver stopped "
           "before the optimum)";
}

} // namespace

std::vector<DoryTile> dory_tiles(const std::string& id) {
    if (id == "resblock-g1.0-bypass") return {std::begin(kPulpDronetV3), std::end(kPulpDronetV3)};
    if (id == "depthwise-g0.125-nobypass")
        return {std::begin(kTinyPulpDronetV3), std::end(kTinyPulpDronetV3)};
    return {};
}

std::vector<TileComparison> compare_with_dory(const NetworkPlan& plan) {
    std::vector<TileComparison> out;
    const std::vector<DoryTile> dory = dory_tiles(plan.net.id);
    for (size_t i = 0; i < dory.size() && i < plan.net.layers.size(); ++i) {
        const net::Layer& l = plan.net.layers[i];
        const DoryTile& d = dory[i];
        TileComparison c;
        c.layer = l.name;
        c.dory_name = d.dory_name;
        c.ours = plan.layers[i].tiling;
        c.dory = d.y_h ? evaluate_tiling(l, plan.limits, d.y_c, d.y_h, d.y_w)
                       : evaluate_tiling(l, plan.limits, l.out.c, l.out.h, l.out.w);
        const TileDims& o = c.ours.tile;
        c.same = o.n_out == c.dory.tile.n_out && o.h_out == c.dory.tile.h_out && o.w_out == c.dory.tile.w_out;
        if (c.same && d.x_h &&
            (c.dory.tile.h_in != d.x_h || c.dory.tile.w_in != d.x_w || c.dory.tile.n_in != d.x_c))
            c.why = fmt::format("same output tile, but our input tile {}x{}x{} differs from DORY's {}x{}x{}",
                                c.dory.tile.h_in, c.dory.tile.w_in, c.dory.tile.n_in, d.x_h, d.x_w, d.x_c);
        if (!c.same) {
            if (c.ours.single_tile)
                c.why = fmt::format("the whole layer fits our budget of {} B ({} B)",
                                    plan.limits.l1_budget_bytes(), c.ours.footprint_bytes);
            else if (!c.dory.fits)
                c.why = fmt::format("DORY's {} tile needs {} B of L1 in our model, over our budget of {} B",
                                    tile_text(c.dory.tile), c.dory.footprint_bytes,
                                    plan.limits.l1_budget_bytes());
            else if (c.dory.objective < c.ours.objective)
                c.why = fmt::format(
                    "DORY's {} tile fits ({} B) but scores {} under the {} objective, ours {} ({} B) "
                    "scores {}: {}",
                    tile_text(c.dory.tile), c.dory.footprint_bytes, c.dory.objective,
                    plan.limits.objective == TilerObjective::Legacy ? "legacy" : "workload.md C.2",
                    tile_text(o), c.ours.footprint_bytes, c.ours.objective, cause(l));
            else
                c.why = fmt::format("tie at objective {}: both are optima, the solver's order decides",
                                    c.ours.objective);
        }
        out.push_back(c);
    }
    return out;
}

} // namespace gap8::plan
