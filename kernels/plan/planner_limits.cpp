#include "kernels/plan/planner_limits.h"

#include <iterator>
#include <string_view>

namespace gap8::plan {

namespace {

constexpr LimitSource kSources[] = {
    {"l1_bytes", 65536,
     "GAP8 cluster TCDM 64 KiB (GAP8 datasheet; DORY's HW_description.json rounds it to 64,000, workload.md "
     "C.1)"},
    {"cores", 8, "cluster cores; the released app runs CORE=8 (workload.md section 0)"},
    {"stack_core0_bytes", 3500, "DORY GAP8 HW_description.json, core 0 stack (workload.md C.1)"},
    {"stack_other_bytes", 3400, "DORY GAP8 HW_description.json, cores 1-7 stack each (workload.md C.1)"},
    {"tiler_reserved_bytes", 40,
     "the '+ 40' of DORY's L1 memory constraint (tiler_conv2d.py, workload.md C.2)"},
};

int64_t value_of(const char* name) {
    for (const LimitSource& s : kSources)
        if (std::string_view(s.name) == name) return s.value;
    return 0;
}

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
    l.l1_bytes = value_of("l1_bytes");
    l.cores = int(value_of("cores"));
    l.stack_core0_bytes = value_of("stack_core0_bytes");
    l.stack_other_bytes = value_of("stack_other_bytes");
    l.tiler_reserved_bytes = value_of("tiler_reserved_bytes");
    return l;
}

} // namespace gap8::plan
