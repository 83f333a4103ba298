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

/// One drawn quantity: sample i is the window [i, i + 1) x dt_s, the last one [n - 1, n - 1) x dt_s +
/// last_dt_s (a run's last window ends with the run, and may be shorter).
struct Series {
    std::string name;
    std::string color;
    bool dashed;
    double dt_s;
    double last_dt_s;
    std::vector<double> values; ///< SI (W or A): a window's energy (or charge) over its own length
    double start_s(size_t i) const { return (double)i * dt_s; }
    double end_s(size_t i) const {
        return i + 1 < values.size() ? (double)(i + 1) * dt_s : start_s(i) + last_dt_s;
    }
};

constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#333333"}; // FC, cluster, total
/// Band fills by layer number, so that a layer has one colour in every frame (pale: the series stay legible).
constexpr const char* kBandFill[] = {"#d6e4f2", "#fde0c2", "#d5ecd0", "#f8d3d3", "#e2dcef",
                                     "#eadbd2", "#f6d9ea", "#e4e4e4", "#ececc8", "#d0eef2"};
constexpr int kLabelRows = 3;

/// Every size of the figure, in px: the screen preset's, scaled for a column.
struct Style {
    double scale;
    double label_font, text_font, axis_font, title_font, subtitle_font, panel_title_font, panel_subtitle_font;
    double label_row, legend_line, key_line, min_plot_h;
    double margin_left, margin_right, gap;
    double px(double screen_px) const { return screen_px * scale; }
};

Style style_of(PlotSize size) {
    // At 336 px = 3.5 in, 0.8 keeps the smallest font (the labels and the key) at 9.6 px = 7.2 pt.
    // The plot box keeps 150 px (1.6 in) there, however long the key.
    bool column = size == PlotSize::Column;
    double k = column ? 0.8 : 1.0;
    return {k,      12 * k,   13 * k, 14 * k, 18 * k, 14 * k,
            15 * k, 12.5 * k, 15 * k, 19 * k, 18 * k, column ? 150.0 : 120.0,
            84 * k, 24 * k,   70 * k};
}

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
                       dt,
                       {}});
    if (power && domains.size() > 1) out.push_back({"total power" + suffix, kColors[2], dashed, dt, dt, {}});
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
    // A run's last window ends with the run (run_end_ps): its energy over its own length is its power.
    uint64_t period_ps = t.info.sample_period_ps(), end_ps = run_end_ps(t.info.comment);
    if (rows > 0 && rows == run && end_ps > (rows - 1) * period_ps && end_ps < rows * period_ps) {
        uint64_t last_ps = end_ps - (rows - 1) * period_ps;
        for (Series& s : out)
            s.last_dt_s = (double)last_ps * 1e-12, s.values.back() *= (double)period_ps / (double)last_ps;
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

/// `font_px`, or less so that `text` fits in `width_px` (a long title in a column figure).
double fit_font(const std::string& text, double font_px, double width_px) {
    double w = text_width_px(text, font_px);
    return w > width_px ? font_px * width_px / w : font_px;
}

/// `text` in lines that fit `width_px`, broken after ", " where it can be (none when it is empty).
std::vector<std::string> wrap_text(const std::string& text, double font_px, double width_px) {
    std::vector<std::string> lines;
    std::string line;
    for (size_t at = 0; at < text.size();) {
        size_t comma = text.find(", ", at);
        std::string part = text.substr(at, comma == std::string::npos ? std::string::npos : comma + 2 - at);
        at = comma == std::string::npos ? text.size() : comma + 2;
        if (!line.empty() && text_width_px(line + part, font_px) > width_px) {
            lines.push_back(line.substr(0, line.find_last_not_of(", ") + 1));
            line.clear();
        }
        line += part;
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

/// What one panel shows.
struct PanelInput {
    std::vector<Series> series;
    std::vector<Marker> markers;
    double marker_dt_s = 0;
    /// The main trace's total power (or current) per window, for the key's energy and power.
    Series total{"", "", false, 0, 0, {}};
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

/// One layer in the key: its number (from 0, in order of first appearance: a run's table index), name,
/// and its time and energy (all its bands together).
struct KeyEntry {
    int number;
    std::string name;
    double duration_s; ///< all its bands together
    double energy;     ///< J (or C for a current-only trace), all its bands together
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
    std::vector<double> frame_x; ///< where a frame starts, after the first: between two bands
    double x(double t_s) const { return left + t_s * ts.factor / xhi * width; }
};

/// Time and energy of samples [first, end) of `total`.
std::pair<double, double> window_sum(const Series& total, uint64_t first, uint64_t end) {
    double t = 0, e = 0;
    for (uint64_t k = first; k < end && k < total.values.size(); ++k) {
        double len = total.end_s(k) - total.start_s(k);
        t += len, e += total.values[k] * len;
    }
    return {t, e};
}

/// A key entry's text: "N name TIME, ENERGY, POWER" (the mean of a band; "×K" when it ran K times), or
/// "N name NOTE" with the caller's note.
std::string key_text(const KeyEntry& k, const PanelLayout& p, const YAxis& y, Scale es,
                     const std::map<std::string, std::string>& notes) {
    if (auto it = notes.find(k.name); it != notes.end())
        return fmt::format("{} {} {}", k.number, k.name, it->second);
    double t = k.duration_s / k.bands, e = k.energy / k.bands;
    std::string text =
        fmt::format("{} {} {:.3g} {}s, {:.3g} {}{}, {:.3g} {}{}", k.number, k.name, t * p.ts.factor,
                    p.ts.prefix, e * es.factor, es.prefix, y.power ? "J" : "C",
                    t > 0 ? e / t * y.scale.factor : 0.0, y.scale.prefix, y.power ? "W" : "A");
    if (k.bands > 1) text += fmt::format(" \u00d7{}", k.bands);
    return text;
}

PanelLayout layout_panel(const PanelInput& in, const YAxis& y, const Style& st,
                         const std::map<std::string, std::string>& notes, double left, double width) {
    PanelLayout p;
    p.left = left, p.width = width;
    for (const Series& s : in.series)
        if (!s.values.empty()) p.t_end_s = std::max(p.t_end_s, s.end_s(s.values.size() - 1));
    if (p.t_end_s <= 0) p.t_end_s = 1;
    p.ts = p.t_end_s >= 1 ? Scale{1, ""} : p.t_end_s >= 1e-3 ? Scale{1e3, "m"} : Scale{1e6, "\u00b5"};
    p.xhi = p.t_end_s * p.ts.factor;
    p.xstep = nice_step(p.xhi, std::max(2, (int)(width / st.px(110))));

    std::map<std::string, size_t> key_of; // name -> index in p.key: a name has one number in all frames
    int last_number = -1;
    for (const Marker& m : in.markers) {
        auto [it, fresh] = key_of.emplace(m.name, p.key.size());
        if (fresh) p.key.push_back({(int)p.key.size(), m.name, 0, 0, 0});
        KeyEntry& k = p.key[it->second];
        auto [t, e] = window_sum(in.total, m.first_sample, m.end_sample);
        k.duration_s += t, k.energy += e, k.bands += 1;
        double x0 = p.x(m.first_sample * in.marker_dt_s), x1 = p.x(m.end_sample * in.marker_dt_s);
        if (m.end_sample >= in.total.values.size() && !in.total.values.empty())
            x1 = p.x(in.total.end_s(in.total.values.size() - 1)); // up to the run's end
        // Numbers start again: a new frame (an inference), marked between the two bands.
        if (k.number <= last_number && !p.bands.empty()) p.frame_x.push_back((p.bands.back().x1 + x0) / 2);
        last_number = k.number;
        p.bands.push_back({x0, x1, m.name, k.number});
    }
    p.labels = place_band_labels(p.bands, left, left + width, kLabelRows, st.label_font);
    for (const BandLabel& l : p.labels)
        p.label_rows = std::max(p.label_rows, l.row + 1);
    if (!p.bands.empty() && p.label_rows == 0) p.label_rows = 1;

    // The key: every layer with its number, time, energy and power.
    if (!p.key.empty()) {
        double max_e = 0;
        for (const KeyEntry& k : p.key)
            max_e = std::max(max_e, std::fabs(k.energy / k.bands));
        Scale es = si_prefix(max_e);
        std::vector<double> widths;
        for (const KeyEntry& k : p.key) {
            p.key_text.push_back(key_text(k, p, y, es, notes));
            widths.push_back(st.label_font * 1.3 + text_width_px(p.key_text.back(), st.label_font));
        }
        // In columns of the widest entry, so that the key reads as a table.
        double column = *std::max_element(widths.begin(), widths.end());
        p.key_pos = flow(std::vector<double>(widths.size(), column), width, st.px(16));
    }
    std::vector<double> widths;
    for (const Series& s : in.series)
        widths.push_back(st.px(34) + text_width_px(s.name, st.text_font));
    p.legend_pos = flow(widths, width, st.px(22));
    return p;
}

/// The points of a series as steps: each window a horizontal segment over its time; when there are more
/// windows than pixel columns, each column drawn from its maximum (a step over the column) down to its
/// minimum, so that no peak is lost.
std::string step_points(const Series& s, const PanelLayout& p, const YAxis& y, double top, double height) {
    std::string points;
    auto add = [&](double t, double v) {
        points += svg_num(p.x(t)) + "," +
                  svg_num(top + height - (v * y.scale.factor - y.lo) / (y.hi - y.lo) * height) + " ";
    };
    size_t n = s.values.size(), columns = std::max<size_t>(1, (size_t)p.width);
    if (n <= 2 * columns) {
        for (size_t i = 0; i < n; ++i)
            add(s.start_s(i), s.values[i]), add(s.end_s(i), s.values[i]);
    } else {
        for (size_t c = 0; c < columns; ++c) {
            size_t a = c * n / columns, b = std::max(a + 1, (c + 1) * n / columns);
            auto [mn, mx] = std::minmax_element(s.values.begin() + a, s.values.begin() + b);
            add(s.start_s(a), *mx), add(s.end_s(b - 1), *mx), add(s.end_s(b - 1), *mn);
        }
    }
    if (!points.empty()) points.pop_back();
    return points;
}

/// Draws panel `in` with plot box (p.left, top, p.width, height).
void draw_panel(SvgWriter& svg, const PanelInput& in, const PanelLayout& p, const YAxis& y, const Style& st,
                double top, double height, int index, bool y_label, double title_top) {
    double left = p.left, pw = p.width, ph = height;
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
                     {"y", svg_num(title_top + st.px(16))},
                     {"text-anchor", "middle"},
                     {"font-size", svg_num(fit_font(in.title.title, st.panel_title_font, pw))},
                     {"font-weight", "bold"}},
                    in.title.title);
    if (!in.title.subtitle.empty())
        svg.element("text",
                    {{"x", svg_num(left + pw / 2)},
                     {"y", svg_num(title_top + st.px(in.title.title.empty() ? 16 : 34))},
                     {"text-anchor", "middle"},
                     {"font-size", svg_num(fit_font(in.title.subtitle, st.panel_subtitle_font, pw))},
                     {"fill", "#444"}},
                    in.title.subtitle);

    // Layers: a shaded band each, in its layer's colour, its label above the plot box (a leader line where
    // it is not obvious).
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
                             {"fill", kBandFill[b.number % std::size(kBandFill)]}});
        if (const BandLabel* l = label_of[i]) {
            double base = top - st.px(5) - st.label_row * l->row;
            if (l->leader)
                svg.element("line", {{"x1", svg_num((b.x0 + b.x1) / 2)},
                                     {"y1", svg_num(top)},
                                     {"x2", svg_num(l->x)},
                                     {"y2", svg_num(base + st.px(2))},
                                     {"stroke", "#999"},
                                     {"stroke-width", "0.7"}});
            svg.element("text",
                        {{"x", svg_num(l->x)},
                         {"y", svg_num(base - st.px(1))},
                         {"text-anchor", "middle"},
                         {"font-size", svg_num(st.label_font)},
                         {"fill", "#333"}},
                        l->text);
        }
        svg.close();
    }
    // Frames (inferences) apart: a dashed line where the layer numbers start again.
    if (!p.frame_x.empty()) {
        svg.open(
            "g",
            {{"class", "frames"}, {"stroke", "#555"}, {"stroke-width", "1"}, {"stroke-dasharray", "4 3"}});
        for (double x : p.frame_x)
            svg.element("line", {{"class", "frame-separator"},
                                 {"x1", svg_num(x)},
                                 {"x2", svg_num(x)},
                                 {"y1", svg_num(top)},
                                 {"y2", svg_num(top + ph)}});
        svg.close();
    }

    // Grid, ticks and axes.
    svg.open("g", {{"class", "axes"}, {"font-size", svg_num(st.text_font)}, {"fill", "#222"}});
    for (double v = y.lo; v <= y.hi + y.step / 2; v += y.step) {
        double yy = top + ph - (v - y.lo) / (y.hi - y.lo) * ph;
        svg.element("line", {{"x1", svg_num(left)},
                             {"x2", svg_num(left + pw)},
                             {"y1", svg_num(yy)},
                             {"y2", svg_num(yy)},
                             {"stroke", "#ccc"},
                             {"stroke-width", "0.6"}});
        svg.element("text",
                    {{"x", svg_num(left - st.px(8))}, {"y", svg_num(yy + st.px(4))}, {"text-anchor", "end"}},
                    fmt::format("{:g}", std::fabs(v) < y.step / 2 ? 0.0 : v));
    }
    for (double t = 0; t <= p.xhi + p.xstep / 2; t += p.xstep) {
        double x = left + t / p.xhi * pw;
        if (x > left + pw + 0.5) break;
        svg.element("line", {{"x1", svg_num(x)},
                             {"x2", svg_num(x)},
                             {"y1", svg_num(top + ph)},
                             {"y2", svg_num(top + ph + st.px(5))},
                             {"stroke", "#222"}});
        svg.element("text",
                    {{"x", svg_num(x)}, {"y", svg_num(top + ph + st.px(19))}, {"text-anchor", "middle"}},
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
                 {"y", svg_num(top + ph + st.px(40))},
                 {"text-anchor", "middle"},
                 {"font-size", svg_num(st.axis_font)}},
                fmt::format("time ({}s)", p.ts.prefix));
    if (y_label) {
        double ymid = top + ph / 2, x = left - st.px(62);
        svg.element(
            "text",
            {{"x", svg_num(x)},
             {"y", svg_num(ymid)},
             {"text-anchor", "middle"},
             {"font-size", svg_num(st.axis_font)},
             {"transform", fmt::format("rotate(-90 {} {})", svg_num(x), svg_num(ymid))}},
            fmt::format("{} ({}{})", y.power ? "power" : "current", y.scale.prefix, y.power ? "W" : "A"));
    }
    svg.close();

    // The series, as steps over their windows.
    svg.open("g", {{"class", "series"}, {"clip-path", "url(#" + clip + ")"}, {"fill", "none"}});
    for (const Series& s : in.series) {
        SvgWriter::Attrs a{{"points", step_points(s, p, y, top, ph)},
                           {"stroke", s.color},
                           {"stroke-width", svg_num(st.px(1.4))}};
        if (s.dashed) a.push_back({"stroke-dasharray", "6 3"});
        svg.element("polyline", a);
    }
    svg.close();

    // Legend under the axis label: one entry per series, wrapped to the panel's width.
    double legend_top = top + ph + st.px(50);
    svg.open("g", {{"class", "legend"}, {"font-size", svg_num(st.text_font)}});
    for (size_t i = 0; i < in.series.size(); ++i) {
        double x = left + p.legend_pos[i].x,
               yy = legend_top + st.legend_line * p.legend_pos[i].line + st.px(10);
        SvgWriter::Attrs a{{"x1", svg_num(x)},
                           {"x2", svg_num(x + st.px(26))},
                           {"y1", svg_num(yy - st.px(4))},
                           {"y2", svg_num(yy - st.px(4))},
                           {"stroke", in.series[i].color},
                           {"stroke-width", "2"}};
        if (in.series[i].dashed) a.push_back({"stroke-dasharray", "6 3"});
        svg.element("line", a);
        svg.element("text", {{"x", svg_num(x + st.px(32))}, {"y", svg_num(yy)}}, in.series[i].name);
    }
    svg.close();

    // The key: every layer, a swatch of its colour, its number, name, time, energy and power.
    if (!p.key_pos.empty()) {
        double key_top = legend_top + st.legend_line * flow_lines(p.legend_pos) + st.px(6);
        svg.open("g", {{"class", "key"}, {"font-size", svg_num(st.label_font)}, {"fill", "#333"}});
        for (size_t i = 0; i < p.key.size(); ++i) {
            double x = left + p.key_pos[i].x, yy = key_top + st.key_line * p.key_pos[i].line + st.px(10);
            svg.element("rect", {{"x", svg_num(x)},
                                 {"y", svg_num(yy - st.label_font * 0.8)},
                                 {"width", svg_num(st.label_font * 0.9)},
                                 {"height", svg_num(st.label_font * 0.9)},
                                 {"fill", kBandFill[p.key[i].number % std::size(kBandFill)]},
                                 {"stroke", "#999"},
                                 {"stroke-width", "0.5"}});
            svg.element("text",
                        {{"x", svg_num(x + st.label_font * 1.3)},
                         {"y", svg_num(yy)},
                         {"data-number", std::to_string(p.key[i].number)}},
                        p.key_text[i]);
        }
        svg.close();
    }
}

std::string render(const std::vector<PanelInput>& panels, const PlotOptions& o, bool power) {
    YAxis y = y_axis(panels, power);
    Style st = style_of(o.size);
    double n = (double)panels.size();
    double pw = (o.width_px - st.margin_left - st.margin_right - (n - 1) * st.gap) / n;
    std::vector<PanelLayout> layouts;
    int label_rows = 0, legend_lines = 0, key_lines = 0;
    bool panel_titles = false, panel_subtitles = false;
    for (size_t i = 0; i < panels.size(); ++i) {
        layouts.push_back(
            layout_panel(panels[i], y, st, o.key_notes, st.margin_left + (double)i * (pw + st.gap), pw));
        label_rows = std::max(label_rows, layouts.back().label_rows);
        legend_lines = std::max(legend_lines, flow_lines(layouts.back().legend_pos));
        key_lines = std::max(key_lines, flow_lines(layouts.back().key_pos));
        panel_titles |= !panels[i].title.title.empty();
        panel_subtitles |= !panels[i].title.subtitle.empty();
    }
    std::vector<std::string> sub_lines = wrap_text(o.subtitle, st.subtitle_font, o.width_px - st.px(16));
    double title_h = st.px((o.title.empty() ? 0 : 30) + 20 * (double)sub_lines.size() + 10);
    double panel_title_h = st.px((panel_titles ? 20 : 0) + (panel_subtitles ? 18 : 0) +
                                 (panel_titles || panel_subtitles ? 8 : 0));
    double top = title_h + panel_title_h + st.label_row * label_rows + st.px(6);
    double bottom = st.px(50) + st.legend_line * legend_lines +
                    (key_lines ? st.key_line * key_lines + st.px(6) : 0) + st.px(8);
    int height = std::max(o.height_px, (int)std::ceil(top + bottom + st.min_plot_h));
    double ph = height - top - bottom;

    SvgWriter svg(o.width_px, height);
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    if (!o.title.empty())
        svg.element("text",
                    {{"x", svg_num(o.width_px / 2.0)},
                     {"y", svg_num(st.px(28))},
                     {"text-anchor", "middle"},
                     {"font-size", svg_num(fit_font(o.title, st.title_font, o.width_px - st.px(16)))},
                     {"font-weight", "bold"}},
                    o.title);
    for (size_t i = 0; i < sub_lines.size(); ++i)
        svg.element("text",
                    {{"x", svg_num(o.width_px / 2.0)},
                     {"y", svg_num(st.px((o.title.empty() ? 28 : 50) + 20 * (double)i))},
                     {"text-anchor", "middle"},
                     {"font-size", svg_num(fit_font(sub_lines[i], st.subtitle_font, o.width_px - st.px(16)))},
                     {"fill", "#333"}},
                    sub_lines[i]);
    for (size_t i = 0; i < panels.size(); ++i)
        draw_panel(svg, panels[i], layouts[i], y, st, top, ph, (int)i, i == 0, title_h);
    return svg.finish();
}

PanelInput panel_of(const Trace& t, const std::string& suffix, bool dashed, bool& power) {
    PanelInput p;
    p.series = series_of(t, suffix, dashed, power);
    p.markers = markers_of(t);
    p.marker_dt_s = t.info.sample_period_s();
    // The total: the last series when there are two domains with power, else the one domain's.
    if (!p.series.empty()) {
        p.total = p.series.back();
        if (p.series.size() == 2) // two current-only domains: their sum
            for (size_t k = 0; k < p.total.values.size(); ++k)
                p.total.values[k] += p.series[0].values[k];
    }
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
                    field.starts_with("markers=") || field.starts_with("run_samples=") ||
                    field.starts_with("run_end_ps=");
        if (!skip) sub.append(sub.empty() ? "" : ", ").append(field);
        start = end + 1;
    }
    return {file, sub};
}

std::string file_label(const std::string& p) {
    size_t slash = p.find_last_of('/');
    if (slash == std::string::npos || slash == 0) return p;
    size_t before = p.find_last_of('/', slash - 1);
    return before == std::string::npos ? p : p.substr(before + 1);
}

std::string trace_label(const Trace& t, const std::string& path) {
    const std::string& c = t.info.comment;
    const std::string run = "gap8sim run; ";
    if (!c.starts_with(run)) return file_label(path);
    size_t end = std::min(c.find(';', run.size()), c.size());
    std::string label = c.substr(run.size(), end - run.size());
    return label.empty() ? file_label(path) : label;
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
