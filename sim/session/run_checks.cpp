#include "sim/session/run_checks.h"

#include <fmt/format.h>

#include "kernels/plan/dory_tiles.h"
#include "kernels/plan/planner_limits.h"
#include "kernels/run/runner_program.h"
#include "kernels/run/trace_preflight_inputs.h"
#include "sim/session/request_error.h"

namespace gap8::session {

trace::TracePreflight preflight_traces(const run::RunSpec& spec, const std::string& dir) {
    try {
        return trace::preflight_run_traces(run::trace_preflight_inputs(spec, dir));
    } catch (const trace::TraceError& e) {
        std::string why = e.what();
        if (why.starts_with(dir + ": ")) why.erase(0, dir.size() + 2); // named once, by the option
        throw RequestError(fmt::format("--trace-dir {}: {}", dir, why));
    }
}

void check_network_fits(const run::RunSpec& spec, const std::string& l1_budget_origin) {
    const int64_t l1_bytes = plan::planner_limits(spec.platform).l1_bytes;
    if (spec.l1_budget_bytes > l1_bytes)
        throw RequestError(
            fmt::format("{}: {} is more than the L1 of the configuration (cluster.tcdm.size_bytes = {})",
                        l1_budget_origin, spec.l1_budget_bytes, l1_bytes));
    const int64_t heap_bytes = run::runner_program(spec.platform).memory.l1_heap_bytes;
    if (spec.l1_budget_bytes > heap_bytes)
        throw RequestError(fmt::format("{}: {} is more than the layer runner's L1 buffer, {} bytes (L1 minus "
                                       "the stacks of the 8 cores and the runtime's L1 data)",
                                       l1_budget_origin, spec.l1_budget_bytes, heap_bytes));
    if (spec.tiles == run::Tiles::Dory) {
        const std::string id = spec.model ? spec.model->net.id : net::variant_id(spec.variant);
        if (plan::dory_tiles(id).empty())
            throw RequestError(
                fmt::format("--tiles dory: DORY's tiles are known for resblock-g1.0-bypass (PULP-Dronet "
                            "v3) and depthwise-g0.125-nobypass (Tiny-PULP-Dronet v3), not for {}",
                            id));
    }
}

} // namespace gap8::session
