#pragma once
// The figure options `trace plot` and `trace compare -o` share: --title (given empty: no title), --width
// (px or the `column` preset), --height, --format (svg or pdf, else from the output's extension).
#include <optional>
#include <string>

#include <boost/program_options.hpp>

#include "sim/trace/pdf_figure.h"
#include "sim/trace/power_plot.h"

namespace gap8::cli {

struct FigureArgs {
    std::optional<std::string> title; ///< set when --title was given, even empty
    std::string width, height, format;
};

/// Adds --title, --width, --height and --format to `desc`, stored into `args`; `title_default` says what
/// the title is without --title.
void add_figure_options(boost::program_options::options_description& desc, FigureArgs& args,
                        const std::string& title_default);

/// Applies `args` to `options`: the size preset and width/height in px (`screen_width_px` is the default
/// width, e.g. 1440 for two panels; the column preset is `panels` x 336 px wide, 252 px high), the title
/// when given. Throws po::error on a width or height out of range.
void apply_figure_options(const FigureArgs& args, int screen_width_px, int panels,
                          trace::PlotOptions& options);

/// The format of the figure written to `path` (--format, else the extension).
trace::FigureFormat figure_format_of(const FigureArgs& args, const std::string& path);

/// `svg` as the file's bytes: the SVG itself, or it drawn as PDF.
std::string figure_bytes(const std::string& svg, trace::FigureFormat format);

} // namespace gap8::cli
