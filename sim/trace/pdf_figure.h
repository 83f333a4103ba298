#pragma once
// A figure as PDF: the SVG that plot_svg writes, drawn by librsvg onto a cairo PDF surface, so that the
// PDF shows exactly the SVG's drawing (one drawing, two formats) and cairo writes the PDF (fonts embedded).
#include <string>

namespace gap8::trace {

/// The figure file formats.
enum class FigureFormat { Svg, Pdf };

/// The format `--format` names ("svg", "pdf"), or, when it is empty, the one `path`'s extension names
/// (.pdf, any case: PDF; anything else: SVG). Throws TraceError on another `--format`.
FigureFormat figure_format(const std::string& path, const std::string& format);

/// `svg` as a one-page PDF of the same size (1 px = 1/96 in = 0.75 pt), creation date fixed
/// (2026-01-01) so that the same figure gives the same file. Throws TraceError when librsvg refuses the
/// document or cairo fails.
std::string svg_to_pdf(const std::string& svg);

} // namespace gap8::trace
