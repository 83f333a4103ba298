// SVG -> PDF through librsvg and cairo (Debian's librsvg2-dev and libcairo2-dev).
#include "sim/trace/pdf_figure.h"

#include <algorithm>
#include <cctype>
#include <memory>

#include <cairo-pdf.h>
#include <librsvg/rsvg.h>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

namespace {

cairo_status_t append_to(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

[[noreturn]] void fail(const std::string& what, GError* error) {
    std::string message = error ? error->message : "no reason given";
    if (error) g_error_free(error);
    throw TraceError("PDF: " + what + ": " + message);
}

} // namespace

FigureFormat figure_format(const std::string& path, const std::string& format) {
    if (format == "svg") return FigureFormat::Svg;
    if (format == "pdf") return FigureFormat::Pdf;
    if (!format.empty()) throw TraceError("--format: svg or pdf, not " + format);
    std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext == ".pdf" ? FigureFormat::Pdf : FigureFormat::Svg;
}

std::string svg_to_pdf(const std::string& svg) {
    GError* error = nullptr;
    std::unique_ptr<RsvgHandle, void (*)(gpointer)> handle(
        rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error),
        g_object_unref);
    if (!handle) fail("the figure's SVG does not parse", error);
    gdouble width_px = 0, height_px = 0;
    if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width_px, &height_px))
        throw TraceError("PDF: the figure's SVG has no size");
    constexpr double kPtPerPx = 72.0 / 96.0;
    std::string pdf;
    std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
        cairo_pdf_surface_create_for_stream(append_to, &pdf, width_px * kPtPerPx, height_px * kPtPerPx),
        cairo_surface_destroy);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "gap8sim");
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "2026-01-01T00:00:00Z");
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, "2026-01-01T00:00:00Z");
    std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
    RsvgRectangle page{0, 0, width_px * kPtPerPx, height_px * kPtPerPx};
    if (!rsvg_handle_render_document(handle.get(), cr.get(), &page, &error))
        fail("drawing the figure", error);
    cr.reset();
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
        throw TraceError(std::string("PDF: cairo: ") +
                         cairo_status_to_string(cairo_surface_status(surface.get())));
    return pdf;
}

} // namespace gap8::trace
