#pragma once
// `gap8sim sweep plot`: two panels of a sweep's "ok" points, each with its Pareto front marked: fps
// against energy per inference (more fps, less energy), and latency against the L2 peak (both less).
// Colour: the network's gamma; shape: the operating point; every point labelled with its number, and the
// numbers' parameters listed under the panels.
#include <string>
#include <vector>

#include "sim/sweep/results.h"

namespace gap8::sweep {

struct PlotPoint {
    int point = 0;
    double fps = 0, energy_uJ = 0, latency_ms = 0, l2_peak_bytes = 0;
    std::string colour_key; ///< "γ 0.25", or the network for a model
    std::string shape_key;  ///< the opp, else the resolved clocks and supplies
    std::string params;     ///< "network.gamma=0.25 cores=4"
};

/// The points of `rows` that ran ("ok", with fps, energy and an L2 peak).
std::vector<PlotPoint> plot_points(const std::vector<Row>& rows);

/// The figure; `title` heads it. The markers of front points carry class="front" (and a heavier outline),
/// the rest class="dominated".
std::string sweep_plot_svg(const std::vector<PlotPoint>& points, const std::string& title);

} // namespace gap8::sweep
