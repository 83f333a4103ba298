#pragma once
// The overlay plot of `trace compare`: the simulated trace with its layers, and the measured one dashed,
// shifted by the offset found so that the two line up (both cut to the simulated trace's time span).
#include <map>
#include <string>

#include "sim/trace/power_plot.h"
#include "sim/trace/trace_compare.h"

namespace gap8::trace {

/// The key's text per layer name: the table's durations, "sim 15.72 ms, meas 16.98 ms (+8.0 %)" (the mean
/// of its rows and "×K" when a name has K rows; no measured time when aligned by cross-correlation).
std::map<std::string, std::string> compare_key_notes(const CompareResult& result);

/// The SVG (plot_svg): simulated as the main trace, measured as the overlay, in simulated time; the key
/// gives compare_key_notes() unless `options.key_notes` has notes of its own.
std::string compare_overlay_svg(const Trace& measured, const Trace& simulated, const CompareResult& result,
                                const PlotOptions& options);

} // namespace gap8::trace
