#pragma once
// A point's L2/L1 plan: `gap8sim plan`'s totals for the point's network on its platform.
#include "sim/sweep/point_config.h"
#include "sim/sweep/results.h"

namespace gap8::sweep {

/// The plan of the point's network (the family's variant, or its `model`) under the resolved platform's
/// L2, L1 and cores, with its `l1_budget_bytes` if it sets one (else the planner's default, DORY's 38000
/// bytes for a model as gap8sim plan --model). Never throws: an error is the summary's.
PlanSummary plan_point(const Point& p, const ResolvedPoint& r);

} // namespace gap8::sweep
