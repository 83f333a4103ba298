#pragma once
// The plan of one network: per layer its work, its bytes, the L2 live while it runs under each allocator, and
// its L1 tiling; and the totals.
#include <cstdint>
#include <vector>

#include "kernels/net/network.h"
#include "kernels/plan/l1_tiling.h"
#include "kernels/plan/l2_alloc.h"
#include "kernels/plan/planner_limits.h"

namespace gap8::plan {

struct LayerPlan {
    int64_t l2_dynamic_bytes = 0;       ///< L2 live while the layer runs, dynamic allocator
    int64_t l2_dory_prefetch_bytes = 0; ///< the same, DORY's allocator as modelled
    L1Tiling tiling;
};

struct NetworkPlan {
    net::Network net;
    PlannerLimits limits;
    std::vector<LayerPlan> layers; ///< one per net.layers
    int64_t l2_peak_incremental_bytes = 0;
    L2Profile dynamic, dory_prefetch;
    int64_t l1_peak_bytes = 0; ///< largest layer footprint
};

NetworkPlan plan_network(const net::Network& net, const PlannerLimits& limits);

} // namespace gap8::plan
