#include "sim/cli/figure_options.h"

#include "sim/cli/numeric_option.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

/// Largest plot side in px: beyond an 8K screen there is nothing to gain, and the SVG grows with the width
/// (one envelope point per pixel column and series).
constexpr int kMaxPlotSide_px = 8192;

} // namespace

void add_figure_options(po::options_description& desc, FigureArgs& args, const std::string& title_default) {
    desc.add_options()(
        "title", po::value<std::string>()->value_name("T")->notifier([&args](const std::string& t) {
            args.title = t;
        }),
        ("title above the plot; --title \"\" for none (default: " + title_default + ")").c_str()) //
        ("width", po::value(&args.width)->value_name("PX|column"),
         "width in px, 300 to 8192 (default 960, 1440 side by side), or column: one column of a paper, "
         "3.5 in (336 px, 252 px high; two panels 672 px) with fonts scaled to stay legible at that size "
         "(7-11 pt)") //
        ("height", po::value(&args.height)->value_name("PX"),
         "height in px, 200 to 8192 (default 540, column 252); the figure grows when the plot would be too "
         "low") //
        ("format", po::value(&args.format)->value_name("svg|pdf"),
         "svg or pdf (default: pdf for an OUT ending in .pdf, else svg)");
}

void apply_figure_options(const FigureArgs& args, int screen_width_px, int panels, trace::PlotOptions& o) {
    if (args.width == "column") {
        o.size = trace::PlotSize::Column;
        o.width_px = trace::kColumnWidth_px * panels;
        o.height_px = trace::kColumnHeight_px;
    } else {
        o.width_px = screen_width_px;
        if (!args.width.empty()) try {
                o.width_px = (int)parse_integer_option("width", args.width, 300, kMaxPlotSide_px);
            } catch (const po::error&) {
                throw po::error("--width: '" + args.width +
                                "' is not a whole number from 300 to 8192, nor column");
            }
    }
    if (!args.height.empty())
        o.height_px = (int)parse_integer_option("height", args.height, 200, kMaxPlotSide_px);
    if (args.title) o.title = *args.title;
}

trace::FigureFormat figure_format_of(const FigureArgs& args, const std::string& path) {
    if (!args.format.empty() && args.format != "svg" && args.format != "pdf")
        throw po::error("--format: svg or pdf, not " + args.format);
    return trace::figure_format(path, args.format);
}

std::string figure_bytes(const std::string& svg, trace::FigureFormat format) {
    return format == trace::FigureFormat::Pdf ? trace::svg_to_pdf(svg) : svg;
}

} // namespace gap8::cli
