// The power plot: one or two panels, each a plot box with its layer bands, labels, axes, legend and key.
#include "sim/trace/power_plot.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "sim/trace/plot_layout.h"
#include "sim/trace/power_channels.h"
#include "sim/trace/run_comment.h"
#include "sim/trace/svg_writer.h"

namespace gap8::trace {

namespace {

struct Series {
    std::string name;
    std::string color;
    bool dashed;
    double dt_s;
    std::vector<double> values; ///< SI (W or A)
};

constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#333333"}; // FC, cluster, total
constexpr const char* kBandFill[] = {"#dde8f5", "#fbe9d0"};
constexpr double kLabelFont_px = 12, kTextFont_px = 13;
constexpr double kLabelRow_px = 15, kLegendLine_px = 19, kKeyLine_px = 18;
constexpr int kLabelRows = 3;
constexpr double kMinPlotHeight_px = 120;

std::string domain_name(const std::string& label) {
    return label == "fc" ? "FC" : label == "cl" ? "cluster" : label;
}

/// Power per domain and the total (or currents when there is no voltage), in SI units; a gap8sim run's
/// trace up to its run_samples (the rest only pads the last block).
std::vector<Series> series_of(const Trace& t, const std::string& suffix, bool dashed, bool& power) {
    std::vector<Domain> domains = find_domains(t.info);
    power = !domains.empty() &&
            std::all_of(domains.begin(), domains.end(), [](auto& d) { return d.has_power(); });
    std::vector<Series> out;
    double dt = t.info.sample_period_s();
    for (size_t i = 0; i < domains.size(); ++i)
        out.push_back({domain_name(domains[i].label) + (power ? " power" : " current") + suffix,
                       kColors[i],
                       dashed,
                       dt,
                       {}});
    if (power && domains.size() > 1) out.push_back({"total power" + suffix, kColors[2], dashed, dt, {}});
    size_t rows = t.rows(), run = run_samples(t.info.comment);
    if (run > 0 && run < rows) rows = run;
    for (size_t r = 0; r < rows; ++r) {
        double total = 0;
        for (size_t i = 0; i < domains.size(); ++i) {
            double v =
                power ? power_W(t.info, domains[i], t.row(r)) : current_A(t.info, domains[i], t.row(r));
            out[i].values.push_back(v);
            total += v;
        }
        if (out.size() > domains.size()) out.back().values.push_back(total);
    }
    return out;
}

/// A power of ten times 1, 2 or 5 that splits `range` into about `n` steps.
double nice_step(double range, int n) {
    double raw = range / n, mag = std::pow(10.0, std::floor(std::log10(raw)));
    double f = raw / mag;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

struct Scale {
    double factor;
    const char* prefix;
};
Scale si_prefix(double max_abs) {
    if (max_abs >= 1) return {1, ""};
    if (max_abs >= 1e-3) return {1e3, "m"};
    if (max_abs >= 1e-6) return {1e6, "\u00b5"};
    return {1e9, "n"};
}

/// What one panel shows.
struct PanelInput {
    std::vector<Series> series;
    std::vector<Marker> markers;
    double marker_dt_s = 0;
    PanelTitle title;
};

/// The power (or current) axis, shared by all panels.
struct YAxis {
    double lo, hi, step;
    Scale scale;
    bool power;
};

YAxis y_axis(const std::vector<PanelInput>& panels, bool power) {
    double lo = 0, hi = 0;
    for (const PanelInput& p : panels)
        for (const Series& s : p.series)
            for (double v : s.values)
                lo = std::min(lo, v), hi = std::max(hi, v);
    Scale ys = si_prefix(std::max(std::fabs(lo), std::fabs(hi)));
    double ylo = lo * ys.factor, yhi = hi * ys.factor;
    if (yhi - ylo <= 0) yhi = ylo + 1;
    double step = nice_step(yhi - ylo, 6);
    return {std::floor(ylo / step) * step, std::ceil(yhi * 1.04 / step) * step, step, ys, power};
}

/// One layer in the key: its number, name and time (all its bands together).
struct KeyEntry {
    int number;
    std::string name;
    double duration_s; ///< all its bands together
    int bands;
};

/// A panel's geometry, known before anything is drawn.
struct PanelLayout {
    double left = 0, width = 0;
    double t_end_s = 0, xhi = 0, xstep = 0;
    Scale ts{1, ""};
    std::vector<Band> bands;
    std::vector<BandLabel> labels;
    int label_rows = 0;
    std::vector<KeyEntry> key;
    std::vector<FlowPos> key_pos, legend_pos;
    std::vector<std::string> key_text;
    double x(double t_s) const { return left + t_s * ts.factor / xhi * width; }
};

PanelLayout layout_panel(const PanelInput& in, double left, double width) {
    PanelLayout p;
    p.left = left, p.width = width;
    for (const Series& s : in.series)
        p.t_end_s = std::max(p.t_end_s, s.dt_s * (double)s.values.size());
    if (p.t_end_s <= 0) p.t_end_s = 1;
    p.ts = p.t_end_s >= 1 ? Scale{1, ""} : p.t_end_s >= 1e-3 ? Scale{1e3, "m"} : Scale{1e6, "\u00b5"};
    p.xhi = p.t_end_s * p.ts.factor;
    p.xstep = nice_step(p.xhi, std::max(2, (int)(width / 110)));

    std::map<std::string, size_t> key_of; // name -> index in p.key: a name has one number in all frames
    for (const Marker& m : in.markers) {
        auto [it, fresh] = key_of.emplace(m.name, p.key.size());
        if (fresh) p.key.push_back({(int)p.key.size() + 1, m.name, 0, 0});
        p.key[it->second].duration_s += (double)(m.end_sample - m.first_sample) * in.marker_dt_s;
        p.key[it->second].bands += 1;
        p.bands.push_back({p.x(m.first_sample * in.marker_dt_s), p.x(m.end_sample * in.marker_dt_s), m.name,
                           p.key[it->second].number});
    }
    p.labels = place_band_labels(p.bands, left, left + width, kLabelRows, kLabelFont_px);
    for (const BandLabel& l : p.labels)
        p.label_rows = std::max(p.label_rows, l.row + 1);
    if (!p.bands.empty() && p.label_rows == 0) p.label_rows = 1;

    // The key is needed when some band does not show its name.
    size_t named = std::count_if(p.labels.begin(), p.labels.end(),
                                 [&](const BandLabel& l) { return l.text == p.bands[l.band].name; });
    if (named < p.bands.size()) {
        std::vector<double> widths;
        for (const KeyEntry& k : p.key) {
            // The mean time of the layer, and how often it ran (one band per inference).
            std::string text = fmt::format("{} {} {:.3g} {}s", k.number, k.name,
                                           k.duration_s / k.bands * p.ts.factor, p.ts.prefix);
            if (k.bands > 1) text += fmt::format(" \u00d7{}", k.bands);
            widths.push_back(text_width_px(text, kLabelFont_px));
            p.key_text.push_back(std::move(text));
        }
        // In columns of the widest entry, so that the key reads as a table.
        double column = *std::max_element(widths.begin(), widths.end());
        p.key_pos = flow(std::vector<double>(widths.size(), column), width, 16);
    }
    std::vector<double> widths;
    for (const Series& s : in.series)
        widths.push_back(34 + text_width_px(s.name, kTextFont_px));
    p.legend_pos = flow(widths, width, 22);
    return p;
}

/// Draws panel `in` with plot box (p.left, top, p.width, height).
void draw_panel(SvgWriter& svg, const PanelInput& in, const PanelLayout& p, const YAxis& y, double top,
                double height, int index, bool y_label, double title_top) {
    double left = p.left, pw = p.width, ph = height;
    auto Y = [&](double v_si) { return top + ph - (v_si * y.scale.factor - y.lo) / (y.hi - y.lo) * ph; };
    std::string clip = fmt::format("plot-area-{}", index);
    svg.open("defs");
    svg.open("clipPath", {{"id", clip}});
    svg.element("rect",
                {{"x", svg_num(left)}, {"y", svg_num(top)}, {"width", svg_num(pw)}, {"height", svg_num(ph)}});
    svg.close();
    svg.close();

    if (!in.title.title.empty())
        svg.element("text",
                    {{"x", svg_num(left + pw / 2)},
                     {"y", svg_num(title_top + 16)},
                     {"text-anchor", "middle"},
                     {"font-size", "15"},
                     {"font-weight", "bold"}},
                    in.title.title);
    if (!in.title.subtitle.empty())
        svg.element("text",
                    {{"x", svg_num(left + pw / 2)},
                     {"y", svg_num(title_top + (in.title.title.empty() ? 16 : 34))},
                     {"text-anchor", "middle"},
                     {"font-size", "12.5"},
                     {"fill", "#444"}},
                    in.title.subtitle);

    // Layers: a shaded band each, its label above the plot box (a leader line where it is not obvious).
    std::vector<const BandLabel*> label_of(p.bands.size(), nullptr);
    for (const BandLabel& l : p.labels)
        label_of[l.band] = &l;
    for (size_t i = 0; i < p.bands.size(); ++i) {
        const Band& b = p.bands[i];
        svg.open("g", {{"class", "layer"}, {"data-name", b.name}, {"data-number", std::to_string(b.number)}});
        svg.element("rect", {{"x", svg_num(b.x0)},
                             {"y", svg_num(top)},
                             {"width", svg_num(std::max(b.x1 - b.x0, 0.5))},
                             {"height", svg_num(ph)},
                             {"fill", kBandFill[i % 2]}});
        if (const BandLabel* l = label_of[i]) {
            double base = top - 5 - kLabelRow_px * l->row;
            if (l->leader)
                svg.element("line", {{"x1", svg_num((b.x0 + b.x1) / 2)},
                                     {"y1", svg_num(top)},
                                     {"x2", svg_num(l->x)},
                                     {"y2", svg_num(base + 2)},
                                     {"stroke", "#999"},
                                     {"stroke-width", "0.7"}});
            svg.element("text",
                        {{"x", svg_num(l->x)},
                         {"y", svg_num(base - 1)},
                         {"text-anchor", "middle"},
                         {"font-size", svg_num(kLabelFont_px)},
                         {"fill", "#333"}},
                        l->text);
        }
        svg.close();
    }

    // Grid, ticks and axes.
    svg.open("g", {{"class", "axes"}, {"font-size", svg_num(kTextFont_px)}, {"fill", "#222"}});
    for (double v = y.lo; v <= y.hi + y.step / 2; v += y.step) {
        double yy = top + ph - (v - y.lo) / (y.hi - y.lo) * ph;
        svg.element("line", {{"x1", svg_num(left)},
                             {"x2", svg_num(left + pw)},
                             {"y1", svg_num(yy)},
                             {"y2", svg_num(yy)},
                             {"stroke", "#ccc"},
                             {"stroke-width", "0.6"}});
        svg.element("text", {{"x", svg_num(left - 8)}, {"y", svg_num(yy + 4)}, {"text-anchor", "end"}},
                    fmt::format("{:g}", std::fabs(v) < y.step / 2 ? 0.0 : v));
    }
    for (double t = 0; t <= p.xhi + p.xstep / 2; t += p.xstep) {
        double x = left + t / p.xhi * pw;
        if (x > left + pw + 0.5) break;
        svg.element("line", {{"x1", svg_num(x)},
                             {"x2", svg_num(x)},
                             {"y1", svg_num(top + ph)},
                             {"y2", svg_num(top + ph + 5)},
                             {"stroke", "#222"}});
        svg.element("text", {{"x", svg_num(x)}, {"y", svg_num(top + ph + 19)}, {"text-anchor", "middle"}},
                    fmt::format("{:g}", t));
    }
    svg.element("rect", {{"x", svg_num(left)},
                         {"y", svg_num(top)},
                         {"width", svg_num(pw)},
                         {"height", svg_num(ph)},
                         {"fill", "none"},
                         {"stroke", "#222"}});
    svg.element("text",
                {{"x", svg_num(left + pw / 2)},
                 {"y", svg_num(top + ph + 40)},
                 {"text-anchor", "middle"},
                 {"font-size", "14"}},
                fmt::format("time ({}s)", p.ts.prefix));
    if (y_label) {
        double ymid = top + ph / 2, x = left - 62;
        svg.element(
            "text",
            {{"x", svg_num(x)},
             {"y", svg_num(ymid)},
             {"text-anchor", "middle"},
             {"font-size", "14"},
             {"transform", fmt::format("rotate(-90 {} {})", svg_num(x), svg_num(ymid))}},
            fmt::format("{} ({}{})", y.power ? "power" : "current", y.scale.prefix, y.power ? "W" : "A"));
    }
    svg.close();

    // The series: every sample when they fit, else a min/max envelope per pixel column.
    svg.open("g", {{"class", "series"}, {"clip-path", "url(#" + clip + ")"}, {"fill", "none"}});
    for (const Series& s : in.series) {
        std::string points;
        size_t n = s.values.size(), columns = std::max<size_t>(1, (size_t)pw);
        auto add = [&](double t, double v) { points += svg_num(p.x(t)) + "," + svg_num(Y(v)) + " "; };
        if (n <= 2 * columns) {
            for (size_t i = 0; i < n; ++i)
                add(i * s.dt_s, s.values[i]);
        } else {
            for (size_t c = 0; c < columns; ++c) {
                size_t a = c * n / columns, b = std::max(a + 1, (c + 1) * n / columns);
                auto [mn, mx] = std::minmax_element(s.values.begin() + a, s.values.begin() + b);
                add(a * s.dt_s, *mx);
                add(a * s.dt_s, *mn);
            }
        }
        if (!points.empty()) points.pop_back();
        SvgWriter::Attrs a{{"points", points}, {"stroke", s.color}, {"stroke-width", "1.4"}};
        if (s.dashed) a.push_back({"stroke-dasharray", "6 3"});
        svg.element("polyline", a);
    }
    svg.close();

    // Legend under the axis label: one entry per series, wrapped to the panel's width.
    double legend_top = top + ph + 50;
    svg.open("g", {{"class", "legend"}, {"font-size", svg_num(kTextFont_px)}});
    for (size_t i = 0; i < in.series.size(); ++i) {
        double x = left + p.legend_pos[i].x, yy = legend_top + kLegendLine_px * p.legend_pos[i].line + 10;
        SvgWriter::Attrs a{{"x1", svg_num(x)},      {"x2", svg_num(x + 26)},        {"y1", svg_num(yy - 4)},
                           {"y2", svg_num(yy - 4)}, {"stroke", in.series[i].color}, {"stroke-width", "2"}};
        if (in.series[i].dashed) a.push_back({"stroke-dasharray", "6 3"});
        svg.element("line", a);
        svg.element("text", {{"x", svg_num(x + 32)}, {"y", svg_num(yy)}}, in.series[i].name);
    }
    svg.close();

    // The key of the layer numbers, when some band shows its number (or nothing) instead of its name.
    if (!p.key_pos.empty()) {
        double key_top = legend_top + kLegendLine_px * flow_lines(p.legend_pos) + 6;
        svg.open("g", {{"class", "key"}, {"font-size", svg_num(kLabelFont_px)}, {"fill", "#333"}});
        for (size_t i = 0; i < p.key.size(); ++i)
            svg.element("text",
                        {{"x", svg_num(left + p.key_pos[i].x)},
                         {"y", svg_num(key_top + kKeyLine_px * p.key_pos[i].line + 10)},
                         {"data-number", std::to_string(p.key[i].number)}},
                        p.key_text[i]);
        svg.close();
    }
}

std::string render(const std::vector<PanelInput>& panels, const PlotOptions& o, bool power) {
    YAxis y = y_axis(panels, power);
    const double margin_left = 84, margin_right = 24, gap = 70;
    double n = (double)panels.size();
    double pw = (o.width_px - margin_left - margin_right - (n - 1) * gap) / n;
    std::vector<PanelLayout> layouts;
    int label_rows = 0, legend_lines = 0, key_lines = 0;
    bool panel_titles = false, panel_subtitles = false;
    for (size_t i = 0; i < panels.size(); ++i) {
        layouts.push_back(layout_panel(panels[i], margin_left + (double)i * (pw + gap), pw));
        label_rows = std::max(label_rows, layouts.back().label_rows);
        legend_lines = std::max(legend_lines, flow_lines(layouts.back().legend_pos));
        key_lines = std::max(key_lines, flow_lines(layouts.back().key_pos));
        panel_titles |= !panels[i].title.title.empty();
        panel_subtitles |= !panels[i].title.subtitle.empty();
    }
    double title_h = (o.title.empty() ? 0 : 30) + (o.subtitle.empty() ? 0 : 20) + 10;
    double panel_title_h =
        (panel_titles ? 20 : 0) + (panel_subtitles ? 18 : 0) + (panel_titles || panel_subtitles ? 8 : 0);
    double top = title_h + panel_title_h + kLabelRow_px * label_rows + 6;
    double bottom = 50 + kLegendLine_px * legend_lines + (key_lines ? kKeyLine_px * key_lines + 6 : 0) + 8;
    int height = std::max(o.height_px, (int)std::ceil(top + bottom + kMinPlotHeight_px));
    double ph = height - top - bottom;

    SvgWriter svg(o.width_px, height);
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    if (!o.title.empty())
        svg.element("text",
                    {{"x", svg_num(o.width_px / 2.0)},
                     {"y", "28"},
                     {"text-anchor", "middle"},
                     {"font-size", "18"},
                     {"font-weight", "bold"}},
                    o.title);
    if (!o.subtitle.empty())
        svg.element("text",
                    {{"x", svg_num(o.width_px / 2.0)},
                     {"y", o.title.empty() ? "28" : "50"},
                     {"text-anchor", "middle"},
                     {"font-size", "14"},
                     {"fill", "#333"}},
                    o.subtitle);
    for (size_t i = 0; i < panels.size(); ++i)
        draw_panel(svg, panels[i], layouts[i], y, top, ph, (int)i, i == 0, title_h);
    return svg.finish();
}

PanelInput panel_of(const Trace& t, const std::string& suffix, bool dashed, bool& power) {
    PanelInput p;
    p.series = series_of(t, suffix, dashed, power);
    p.markers = markers_of(t);
    p.marker_dt_s = t.info.sample_period_s();
    return p;
}

} // namespace

std::string plot_svg(const Trace& main, const Trace* overlay, const PlotOptions& o) {
    bool power = false, overlay_power = false;
    PanelInput panel = panel_of(main, overlay ? " (" + o.main_name + ")" : "", false, power);
    if (overlay) {
        PanelInput more = panel_of(*overlay, " (" + o.overlay_name + ")", true, overlay_power);
        if (overlay_power != power) throw TraceError("cannot overlay a current-only trace on a power trace");
        panel.series.insert(panel.series.end(), more.series.begin(), more.series.end());
        if (panel.markers.empty()) panel.markers = more.markers, panel.marker_dt_s = more.marker_dt_s;
    }
    if (panel.series.empty()) throw TraceError("nothing to plot: the trace has no current channel (I1/I2)");
    return render({panel}, o, power);
}

PanelTitle panel_title(const Trace& t, const std::string& file) {
    std::string sub;
    const std::string& c = t.info.comment;
    for (size_t start = 0; start < c.size();) {
        size_t end = std::min(c.find(';', start), c.size());
        std::string field = c.substr(start, end - start);
        field.erase(0, field.find_first_not_of(' '));
        field.erase(field.find_last_not_of(' ') + 1);
        bool skip = field.empty() || field == "gap8sim run" || field.starts_with("layers=") ||
                    field.starts_with("markers=") || field.starts_with("run_samples=");
        if (!skip) sub.append(sub.empty() ? "" : ", ").append(field);
        start = end + 1;
    }
    return {file, sub};
}

std::string plot_side_by_side_svg(const Trace& left, const PanelTitle& left_title, const Trace& right,
                                  const PanelTitle& right_title, const PlotOptions& o) {
    bool power_l = false, power_r = false;
    std::vector<PanelInput> panels{panel_of(left, "", false, power_l), panel_of(right, "", false, power_r)};
    if (power_l != power_r)
        throw TraceError("cannot plot a current-only trace and a power trace on the same axis");
    if (panels[0].series.empty() || panels[1].series.empty())
        throw TraceError("nothing to plot: a trace has no current channel (I1/I2)");
    panels[0].title = left_title;
    panels[1].title = right_title;
    return render(panels, o, power_l);
}

} // namespace gap8::trace
