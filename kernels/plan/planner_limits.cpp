#include "kernels/plan/planner_limits.h"

#include <iterator>

namespace gap8::plan {

namespace {

// The planner's own constants, named so that a typo is a compile error. The stacks are DORY's
// reservation, not yet the target runtime's (cluster.stack_core0_bytes / stack_other_bytes, 1 KiB
// each): DORY's generated code runs with these, and the tiles we compare with DORY's assume them.
constexpr LimitSource kStackCore0{"stack_core0_bytes", 3500,
                                  "DORY GAP8 HW_description.json, core 0 stack (workload.md C.1)"};
constexpr LimitSource kStackOther{"stack_other_bytes", 3400,
                                  "DORY GAP8 HW_description.json, cores 1-7 stack each (workload.md C.1)"};
constexpr LimitSource kTilerReserved{
    "tiler_reserved_bytes", 40,
    "the '+ 40' of DORY's L1 memory constraint (tiler_conv2d.py, workload.md C.2)"};

constexpr LimitSource kSources[] = {kStackCore0, kStackOther, kTilerReserved};

} // namespace

int64_t PlannerLimits::l1_budget_bytes() const {
    if (l1_budget_override_bytes) return l1_budget_override_bytes;
    return l1_bytes - stack_core0_bytes - int64_t(cores - 1) * stack_other_bytes;
}

const LimitSource* limit_sources(int& count) {
    count = int(std::size(kSources));
    return kSources;
}

PlannerLimits planner_limits(const Gap8Params& params) {
    PlannerLimits l;
    l.l2_bytes = params.memory.l2.size_bytes;
    l.l1_bytes = params.cluster.tcdm.size_bytes;
    l.cores = int(params.cluster.cores);
    l.stack_core0_bytes = kStackCore0.value;
    l.stack_other_bytes = kStackOther.value;
    l.tiler_reserved_bytes = kTilerReserved.value;
    return l;
}

} // namespace gap8::plan
