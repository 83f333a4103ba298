#include "kernels/plan/planner_limits.h"

#include <iterator>

namespace gap8::plan {

namespace {

// The planner's own constant, named so that a typo is a compile error. Everything else, the stacks
// included, is the platform's (configs/gap8.yaml): the runtime's stacks are the ones L1 loses.
constexpr LimitSource kTilerReserved{
    "tiler_reserved_bytes", 40,
    "the '+ 40' of DORY's L1 memory constraint (tiler_conv2d.py, workload.md C.2)"};

constexpr LimitSource kSources[] = {kTilerReserved};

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
    l.stack_core0_bytes = params.cluster.stack_core0_bytes;
    l.stack_other_bytes = params.cluster.stack_other_bytes;
    l.tiler_reserved_bytes = kTilerReserved.value;
    return l;
}

} // namespace gap8::plan
