#pragma once
// The SVG plot of a power trace, drawn as a paper figure: power of each domain and the total over time,
// the layers shaded, labelled above the plot (a name where it fits, else the layer's number, listed in a
// key under the plot), a title and a subtitle (the operating point), axes in SI units, a legend. A second
// trace is overlaid dashed on the same axes, or drawn in a second panel on the same power axis.
#include <map>
#include <string>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

/// The figure's size class: its fonts, margins and line heights.
enum class PlotSize {
    Screen, ///< 960 x 540 px by default: fonts of 12-18 px
    Column, ///< one column of a two-column paper, 336 px = 3.5 in at 96 px/in: fonts of 7-9 pt at that size
};

/// The column preset's figure: 3.5 in x 2.625 in at 96 px/in (1 px = 0.75 pt in a PDF).
constexpr int kColumnWidth_px = 336, kColumnHeight_px = 252;

struct PlotOptions {
    std::string title;                    ///< first line above the plot (bold); none when empty
    std::string subtitle;                 ///< second line, e.g. the operating point; none when empty
    std::string main_name = "trace";      ///< legend name of the main trace
    std::string overlay_name = "overlay"; ///< legend name of the overlaid one
    int width_px = 960;                   ///< 16:9, readable as a paper figure scaled to a column
    int height_px = 540;                  ///< the whole figure; grows only if the plot would be < 120 px
    PlotSize size = PlotSize::Screen;     ///< fonts and margins (PlotSize::Column: kColumnWidth_px)
    /// A layer's key text after its number and name, by layer name, instead of its time, energy and
    /// power (trace compare: the table's durations); layers not in the map keep theirs.
    std::map<std::string, std::string> key_notes;
};

/// The plot as an SVG document. Plots power (V × merged I) when the trace has a voltage and a current
/// per domain, else the merged currents. Layers come from the trace's markers (or DI1 edges). Traces of
/// different durations and rates share the time axis (each drawn at its own sample spacing).
std::string plot_svg(const Trace& main, const Trace* overlay, const PlotOptions& options);

/// The two title lines of a panel.
struct PanelTitle {
    std::string title, subtitle;
};
/// A trace's panel title: `file` and, for a gap8sim run (comment "gap8sim run; LABEL; OPP; ..."), the
/// label and operating point; else the comment, if any.
PanelTitle panel_title(const Trace& trace, const std::string& file);

/// A file's name in titles and legends: its last two path components ("ee/power.rld"), so that two runs'
/// power.rld are told apart.
std::string file_label(const std::string& path);

/// What a trace is, for a title: a gap8sim run's label (comment "gap8sim run; LABEL; ..."), else
/// file_label(path).
std::string trace_label(const Trace& trace, const std::string& path);

/// Two panels side by side, `left` and `right`, each with its own time axis, layers and key, on the same
/// power axis so that they compare; `options.title`/`subtitle` go above both (none when empty).
std::string plot_side_by_side_svg(const Trace& left, const PanelTitle& left_title, const Trace& right,
                                  const PanelTitle& right_title, const PlotOptions& options);

} // namespace gap8::trace
