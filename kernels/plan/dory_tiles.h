#pragma once
// The tiles DORY generated for the two deployed networks (workload.md A.6), and the comparison with ours.
#include <string>
#include <vector>

#include "kernels/plan/plan.h"

namespace gap8::plan {

/// One generated layer: loop counts and the normal tile (output and input extents).
struct DoryTile {
    const char* dory_name;
    int tiles_n, tiles_h, tiles_w;
    int y_h, y_w, y_c; ///< 0: the whole output
    int x_h, x_w, x_c; ///< 0: the whole input
};

/// DORY's tiles for a network id (resblock-g1.0-bypass, depthwise-g0.125-nobypass); empty if none are known.
std::vector<DoryTile> dory_tiles(const std::string& network_id);

struct TileComparison {
    std::string layer, dory_name;
    L1Tiling ours, dory; ///< dory: DORY's tile evaluated with our rules (footprint, fits, objective)
    bool same = false;
    std::string why; ///< for a difference: what in our model makes us choose otherwise
};

/// Our tiling against DORY's, layer by layer (empty when DORY's tiles of this network are not known).
std::vector<TileComparison> compare_with_dory(const NetworkPlan& plan);

} // namespace gap8::plan
