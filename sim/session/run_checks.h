#pragma once
// The checks before a network run: what can be refused before anything is built, so that a bad request
// costs no simulation. Each throws RequestError (a usage error) naming the option or the run file's line.
// Checks to add go here, in check_before_run's order.
#include <string>

#include "kernels/run/network_run.h"

namespace gap8::session {

/// Creates the trace folder (and its parents), so that a path that cannot be one fails at once.
void prepare_trace_dir(const std::string& dir);

/// An L1 budget over the configuration's L1 or over the layer runner's L1 buffer (`l1_budget_origin` says who
/// set it: "--l1-budget-bytes", "FILE:LINE: l1_budget_bytes"), DORY's tiles for a network DORY did not
/// generate.
void check_network_fits(const run::RunSpec& spec, const std::string& l1_budget_origin);

} // namespace gap8::session
