#include "sim/trace/power_plot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "sim/trace/power_channels.h"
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

constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c"};

/// Power per domain and the total (or currents when there is no voltage), in SI units.
std::vector<Series> series_of(const Trace& t, const std::string& suffix, bool dashed, bool& power) {
    std::vector<Domain> domains = find_domains(t.info);
    power = !domains.empty() &&
            std::all_of(domains.begin(), domains.end(), [](auto& d) { return d.has_power(); });
    std::vector<Series> out;
    for (size_t i = 0; i < domains.size(); ++i)
        out.push_back({domains[i].label + (power ? " power" : " current") + suffix,
                       kColors[i],
                       dashed,
                       t.info.sample_period_s(),
                       {}});
    if (power && domains.size() > 1)
        out.push_back({"total power" + suffix, kColors[2], dashed, t.info.sample_period_s(), {}});
    for (size_t r = 0; r < t.rows(); ++r) {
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

} // namespace

std::string plot_svg(const Trace& main, const Trace* overlay, const PlotOptions& o) {
    bool power = false, overlay_power = false;
    std::vector<Series> series = series_of(main, overlay ? " (" + o.main_name + ")" : "", false, power);
    if (overlay) {
        auto more = series_of(*overlay, " (" + o.overlay_name + ")", true, overlay_power);
        if (overlay_power != power) throw TraceError("cannot overlay a current-only trace on a power trace");
        series.insert(series.end(), more.begin(), more.end());
    }
    if (series.empty()) throw TraceError("nothing to plot: the trace has no current channel (I1/I2)");

    double t_end = 0, lo = 0, hi = 0;
    for (const Series& s : series) {
        t_end = std::max(t_end, s.dt_s * (double)s.values.size());
        for (double v : s.values)
            lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (t_end <= 0) t_end = 1;
    Scale ys = si_prefix(std::max(std::fabs(lo), std::fabs(hi)));
    Scale ts = t_end >= 1 ? Scale{1, ""} : t_end >= 1e-3 ? Scale{1e3, "m"} : Scale{1e6, "\u00b5"};
    double ylo = lo * ys.factor, yhi = hi * ys.factor;
    if (yhi - ylo <= 0) yhi = ylo + 1;
    double ystep = nice_step(yhi - ylo, 6);
    ylo = std::floor(ylo / ystep) * ystep;
    yhi = std::ceil(yhi * 1.12 / ystep) * ystep; // headroom for the layer labels
    double xhi = t_end * ts.factor, xstep = nice_step(xhi, 8);

    const double left = 90, right = 20, top = 50, bottom = 60;
    const double pw = o.width_px - left - right, ph = o.height_px - top - bottom;
    auto X = [&](double t_s) { return left + t_s * ts.factor / xhi * pw; };
    auto Y = [&](double v_si) { return top + ph - (v_si * ys.factor - ylo) / (yhi - ylo) * ph; };

    SvgWriter svg(o.width_px, o.height_px);
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    if (!o.title.empty())
        svg.element("text",
                    {{"x", svg_num(o.width_px / 2.0)},
                     {"y", "28"},
                     {"text-anchor", "middle"},
                     {"font-size", "18"},
                     {"font-weight", "bold"}},
                    o.title);
    svg.open("defs");
    svg.open("clipPath", {{"id", "plot-area"}});
    svg.element("rect",
                {{"x", svg_num(left)}, {"y", svg_num(top)}, {"width", svg_num(pw)}, {"height", svg_num(ph)}});
    svg.close();
    svg.close();

    // Layers: one shaded, labelled band per marker.
    std::vector<Marker> markers = markers_of(main);
    const Trace* marked = &main;
    if (markers.empty() && overlay) markers = markers_of(*overlay), marked = overlay;
    double mdt = marked->info.sample_period_s();
    for (size_t i = 0; i < markers.size(); ++i) {
        const Marker& m = markers[i];
        double x0 = X(m.first_sample * mdt), x1 = X(m.end_sample * mdt);
        svg.open("g", {{"class", "layer"}, {"data-name", m.name}});
        svg.element("rect", {{"x", svg_num(x0)},
                             {"y", svg_num(top)},
                             {"width", svg_num(std::max(x1 - x0, 0.5))},
                             {"height", svg_num(ph)},
                             {"fill", i % 2 ? "#fbe9d0" : "#dde8f5"}});
        bool fits = (x1 - x0) > 7.5 * (double)m.name.size() + 6;
        double cx = (x0 + x1) / 2;
        if (fits)
            svg.element("text",
                        {{"x", svg_num(cx)},
                         {"y", svg_num(top + 16)},
                         {"text-anchor", "middle"},
                         {"font-size", "13"},
                         {"fill", "#333"}},
                        m.name);
        else
            svg.element("text",
                        {{"x", svg_num(cx + 4)},
                         {"y", svg_num(top + 6)},
                         {"text-anchor", "end"},
                         {"font-size", "12"},
                         {"fill", "#333"},
                         {"transform", fmt::format("rotate(-90 {} {})", svg_num(cx + 4), svg_num(top + 6))}},
                        m.name);
        svg.close();
    }

    // Grid, ticks and axes.
    svg.open("g", {{"class", "axes"}, {"font-size", "13"}, {"fill", "#222"}});
    for (double v = ylo; v <= yhi + ystep / 2; v += ystep) {
        double y = top + ph - (v - ylo) / (yhi - ylo) * ph;
        svg.element("line", {{"x1", svg_num(left)},
                             {"x2", svg_num(left + pw)},
                             {"y1", svg_num(y)},
                             {"y2", svg_num(y)},
                             {"stroke", "#ccc"},
                             {"stroke-width", "0.6"}});
        svg.element("text", {{"x", svg_num(left - 8)}, {"y", svg_num(y + 4)}, {"text-anchor", "end"}},
                    fmt::format("{:g}", std::fabs(v) < ystep / 2 ? 0.0 : v));
    }
    for (double t = 0; t <= xhi + xstep / 2; t += xstep) {
        double x = left + t / xhi * pw;
        svg.element("line", {{"x1", svg_num(x)},
                             {"x2", svg_num(x)},
                             {"y1", svg_num(top + ph)},
                             {"y2", svg_num(top + ph + 5)},
                             {"stroke", "#222"}});
        svg.element("text", {{"x", svg_num(x)}, {"y", svg_num(top + ph + 20)}, {"text-anchor", "middle"}},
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
                 {"y", svg_num(o.height_px - 15.0)},
                 {"text-anchor", "middle"},
                 {"font-size", "15"}},
                fmt::format("time ({}s)", ts.prefix));
    double ymid = top + ph / 2;
    svg.element("text",
                {{"x", "24"},
                 {"y", svg_num(ymid)},
                 {"text-anchor", "middle"},
                 {"font-size", "15"},
                 {"transform", fmt::format("rotate(-90 24 {})", svg_num(ymid))}},
                fmt::format("{} ({}{})", power ? "power" : "current", ys.prefix, power ? "W" : "A"));
    svg.close();

    // The series: every sample when they fit, else a min/max envelope per pixel column.
    svg.open("g", {{"class", "series"}, {"clip-path", "url(#plot-area)"}, {"fill", "none"}});
    for (const Series& s : series) {
        std::string points;
        size_t n = s.values.size(), columns = (size_t)pw;
        auto add = [&](double t, double v) { points += svg_num(X(t)) + "," + svg_num(Y(v)) + " "; };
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

    // Legend inside the plot area, in the top corner (right, else left) that covers fewer samples.
    double lw = 0;
    for (const Series& s : series)
        lw = std::max(lw, 7.2 * (double)s.name.size());
    lw += 46;
    double ly = top + 26, lh = 20.0 * series.size() + 8;
    auto covered = [&](double x0) {
        size_t n = 0;
        for (const Series& s : series)
            for (size_t i = 0; i < s.values.size(); ++i) {
                double x = X(i * s.dt_s), y = Y(s.values[i]);
                n += x >= x0 && x <= x0 + lw && y >= ly && y <= ly + lh;
            }
        return n;
    };
    double right_x = left + pw - lw - 8, left_x = left + 8;
    double lx = covered(left_x) < covered(right_x) ? left_x : right_x;
    svg.open("g", {{"class", "legend"}, {"font-size", "13"}});
    svg.element("rect", {{"x", svg_num(lx)},
                         {"y", svg_num(ly)},
                         {"width", svg_num(lw)},
                         {"height", svg_num(20.0 * series.size() + 8)},
                         {"fill", "white"},
                         {"fill-opacity", "0.85"},
                         {"stroke", "#888"}});
    for (size_t i = 0; i < series.size(); ++i) {
        double y = ly + 16 + 20.0 * i;
        SvgWriter::Attrs a{{"x1", svg_num(lx + 8)}, {"x2", svg_num(lx + 34)},    {"y1", svg_num(y - 4)},
                           {"y2", svg_num(y - 4)},  {"stroke", series[i].color}, {"stroke-width", "2"}};
        if (series[i].dashed) a.push_back({"stroke-dasharray", "6 3"});
        svg.element("line", a);
        svg.element("text", {{"x", svg_num(lx + 40)}, {"y", svg_num(y)}}, series[i].name);
    }
    svg.close();
    return svg.finish();
}

} // namespace gap8::trace
