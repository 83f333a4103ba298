#pragma once
// The inputs of trace::preflight_run_traces() for a run: the power model's current bounds at the run's
// operating point, and the shortest the run can be (its MACs at the cluster's peak rate).
#include <string>

#include "kernels/run/network_run.h"
#include "sim/tracing/trace_preflight.h"

namespace gap8::run {

/// Peak MACs per cluster core and cycle (RI5CY's 4-way 8-bit SIMD dot product): the run's MACs over this
/// rate of every core is a lower bound of its cluster cycles.
inline constexpr double kPeakMacsPerCoreCycle = 4;

/// `spec` with a sample rate and the folder: the current bounds (power::peak_power_bound at the spec's
/// clocks and supplies) over each supply, and frames x MACs / (4 x cores x cluster clock) as the least
/// simulated time.
trace::TracePreflightInputs trace_preflight_inputs(const RunSpec& spec, const std::string& dir);

} // namespace gap8::run
