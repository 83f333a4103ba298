#include "sim/sweep/point_plan.h"

#include <exception>

#include "kernels/net/family.h"
#include "kernels/net/network.h"
#include "kernels/plan/plan.h"
#include "kernels/plan/plan_report.h"
#include "kernels/plan/planner_limits.h"
#include "platform/gap8/load_params.h"
#include "sim/session/model_source.h"

namespace gap8::sweep {

PlanSummary plan_point(const Point& p, const ResolvedPoint& r) {
    const session::RunChoices& c = p.choices;
    try {
        plan::PlannerLimits limits = plan::planner_limits(load_params(r.platform));
        if (c.l1_budget_bytes) limits.l1_budget_override_bytes = *c.l1_budget_bytes;
        net::Network network;
        if (c.model) {
            const auto m = session::load_model(*c.model, c.bn_bits.value_or(32));
            if (!c.l1_budget_bytes && !m->net.family)
                limits.l1_budget_override_bytes = plan::kDoryL1BufferBytes;
            network = m->net;
        } else {
            const bool bypass = c.bypass.value_or(false), no_bypass = c.bypass && !*c.bypass;
            network = net::build_network(
                net::make_variant(c.network.value_or("resblock"), c.gamma.value_or(1.0), bypass, no_bypass));
        }
        return {.totals = plan::plan_json(plan::plan_network(network, limits))["totals"], .error = {}};
    } catch (const std::exception& e) {
        return {.totals = nullptr, .error = e.what()};
    }
}

} // namespace gap8::sweep
