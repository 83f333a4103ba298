// SVG -> PDF through librsvg and cairo (Debian's librsvg2-dev and libcairo2-dev). They are loaded on the
// first PDF (dlopen), not linked: linked, their ~40 shared libraries (cairo, pango, glib, X11, ...) cost
// every gap8sim process ~14 M host instructions of dynamic linking, PDF or not.
#include "sim/trace/pdf_figure.h"

#include <algorithm>
#include <cctype>
#include <memory>

#include <dlfcn.h>

#include <fmt/format.h>

#include <cairo-pdf.h>
#include <librsvg/rsvg.h>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

namespace {

/// The functions of librsvg, cairo, GObject and GLib that svg_to_pdf calls, from the loaded librsvg (its
/// dependencies bring the others).
struct PdfApi {
    decltype(&::rsvg_handle_new_from_data) rsvg_handle_new_from_data;
    decltype(&::rsvg_handle_get_intrinsic_size_in_pixels) rsvg_handle_get_intrinsic_size_in_pixels;
    decltype(&::rsvg_handle_render_document) rsvg_handle_render_document;
    decltype(&::g_object_unref) g_object_unref;
    decltype(&::g_error_free) g_error_free;
    decltype(&::cairo_pdf_surface_create_for_stream) cairo_pdf_surface_create_for_stream;
    decltype(&::cairo_pdf_surface_set_metadata) cairo_pdf_surface_set_metadata;
    decltype(&::cairo_surface_destroy) cairo_surface_destroy;
    decltype(&::cairo_surface_finish) cairo_surface_finish;
    decltype(&::cairo_surface_status) cairo_surface_status;
    decltype(&::cairo_status_to_string) cairo_status_to_string;
    decltype(&::cairo_create) cairo_create;
    decltype(&::cairo_destroy) cairo_destroy;
};

template <class F>
void bind(void* lib, F& f, const char* name) {
    f = reinterpret_cast<F>(dlsym(lib, name));
    if (!f) throw TraceError(fmt::format("PDF: {} has no {} ({})", GAP8_LIBRSVG_SONAME, name, dlerror()));
}

PdfApi load_pdf_api() {
    void* lib = dlopen(GAP8_LIBRSVG_SONAME, RTLD_NOW | RTLD_LOCAL); // kept for the process's lifetime
    if (!lib)
        throw TraceError(
            fmt::format("PDF: cannot load {} (Debian's librsvg2-2): {}", GAP8_LIBRSVG_SONAME, dlerror()));
    PdfApi api{};
#define GAP8_BIND(name) bind(lib, api.name, #name)
    GAP8_BIND(rsvg_handle_new_from_data);
    GAP8_BIND(rsvg_handle_get_intrinsic_size_in_pixels);
    GAP8_BIND(rsvg_handle_render_document);
    GAP8_BIND(g_object_unref);
    GAP8_BIND(g_error_free);
    GAP8_BIND(cairo_pdf_surface_create_for_stream);
    GAP8_BIND(cairo_pdf_surface_set_metadata);
    GAP8_BIND(cairo_surface_destroy);
    GAP8_BIND(cairo_surface_finish);
    GAP8_BIND(cairo_surface_status);
    GAP8_BIND(cairo_status_to_string);
    GAP8_BIND(cairo_create);
    GAP8_BIND(cairo_destroy);
#undef GAP8_BIND
    return api;
}

const PdfApi& pdf_api() {
    static const PdfApi api = load_pdf_api();
    return api;
}

cairo_status_t append_to(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

[[noreturn]] void fail(const std::string& what, GError* error) {
    std::string message = error ? error->message : "no reason given";
    if (error) pdf_api().g_error_free(error);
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
    const PdfApi& api = pdf_api();
    GError* error = nullptr;
    std::unique_ptr<RsvgHandle, void (*)(gpointer)> handle(
        api.rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error),
        api.g_object_unref);
    if (!handle) fail("the figure's SVG does not parse", error);
    gdouble width_px = 0, height_px = 0;
    if (!api.rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width_px, &height_px))
        throw TraceError("PDF: the figure's SVG has no size");
    constexpr double kPtPerPx = 72.0 / 96.0;
    std::string pdf;
    std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
        api.cairo_pdf_surface_create_for_stream(append_to, &pdf, width_px * kPtPerPx, height_px * kPtPerPx),
        api.cairo_surface_destroy);
    api.cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "gap8sim");
    api.cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "2026-01-01T00:00:00Z");
    api.cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, "2026-01-01T00:00:00Z");
    std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(api.cairo_create(surface.get()), api.cairo_destroy);
    RsvgRectangle page{0, 0, width_px * kPtPerPx, height_px * kPtPerPx};
    if (!api.rsvg_handle_render_document(handle.get(), cr.get(), &page, &error))
        fail("drawing the figure", error);
    cr.reset();
    api.cairo_surface_finish(surface.get());
    if (api.cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
        throw TraceError(std::string("PDF: cairo: ") +
                         api.cairo_status_to_string(api.cairo_surface_status(surface.get())));
    return pdf;
}

} // namespace gap8::trace
