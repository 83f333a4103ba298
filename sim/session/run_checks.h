#pragma once
// The checks before a network run: what can be refused before anything is built, so that a bad request
// costs no simulation. Each throws RequestError (a usage error) naming the option or the run file's line.
// Checks to add go here, in check_before_run's order.
#include <string>

#include "kernels/run/network_run.h"
#include "sim/tracing/trace_preflight.h"

namespace gap8::session {

/// The trace's checks (sim/tracing/trace_preflight.h: the logger's ranges, memory, the folder created,
/// locked and probed, the disk), after the input's so that a refused input creates no folder. The result
/// holds the folder's lock until the trace set is written.
trace::TracePreflight preflight_traces(const run::RunSpec& spec, const std::string& dir);

/// An L1 budget over the configuration's L1 or over the layer runner's L1 buffer (`l1_budget_origin` says who
/// set it: "--l1-budget-bytes", "FILE:LINE: l1_budget_bytes"), DORY's tiles for a network DORY did not
/// generate.
void check_network_fits(const run::RunSpec& spec, const std::string& l1_budget_origin);

} // namespace gap8::session
