#pragma once
// The SVG plot of a power trace: power of each domain and the total over time, the layers shaded and
// labelled, axes with units, a legend; optionally a second trace overlaid (dashed), e.g. measured vs
// simulated.
#include <string>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

struct PlotOptions {
    std::string title;
    std::string main_name = "trace";      ///< legend name of the main trace
    std::string overlay_name = "overlay"; ///< legend name of the overlaid one
    int width_px = 960;                   ///< 16:9, readable as a paper figure scaled to a column
    int height_px = 540;
};

/// The plot as an SVG document. Plots power (V × merged I) when the trace has a voltage and a current
/// per domain, else the merged currents. Layers come from the trace's markers (or DI1 edges).
std::string plot_svg(const Trace& main, const Trace* overlay, const PlotOptions& options);

} // namespace gap8::trace
