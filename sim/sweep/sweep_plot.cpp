#include "sim/sweep/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>

#include <fmt/format.h>

#include "sim/sweep/pareto.h"
#include "sim/trace/plot_layout.h"
#include "sim/trace/svg_writer.h"

namespace gap8::sweep {

namespace {

using trace::svg_num;
using trace::SvgWriter;

/// Colours by gamma (the family's four first, in order), then for any other key.
constexpr const char* kColours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a",
                                    "#66a61e", "#e6ab02", "#a6761d", "#666666"};
constexpr int kShapes = 6; // circle, square, triangle up, diamond, triangle down, star

std::string marker_path(int shape, double x, double y, double r) {
    auto p = [](double a, double b) { return svg_num(a) + "," + svg_num(b); };
    switch (shape % kShapes) {
    case 1:
        return fmt::format("M{}H{}V{}H{}Z", p(x - r, y - r), svg_num(x + r), svg_num(y + r), svg_num(x - r));
    case 2:
        return fmt::format("M{}L{}L{}Z", p(x, y - 1.2 * r), p(x + 1.1 * r, y + 0.8 * r),
                           p(x - 1.1 * r, y + 0.8 * r));
    case 3:
        return fmt::format("M{}L{}L{}L{}Z", p(x, y - 1.3 * r), p(x + 1.3 * r, y), p(x, y + 1.3 * r),
                           p(x - 1.3 * r, y));
    case 4:
        return fmt::format("M{}L{}L{}Z", p(x, y + 1.2 * r), p(x + 1.1 * r, y - 0.8 * r),
                           p(x - 1.1 * r, y - 0.8 * r));
    case 5: {
        std::string d;
        for (int k = 0; k < 10; ++k) {
            const double a = -M_PI / 2 + k * M_PI / 5, rr = k % 2 ? 0.55 * r : 1.35 * r;
            d += k ? "L" : "M";
            d += p(x + rr * std::cos(a), y + rr * std::sin(a));
        }
        return d + "Z";
    }
    default:
        return fmt::format("M{}a{},{} 0 1,0 {},0a{},{} 0 1,0 {},0", p(x - r, y), svg_num(r), svg_num(r),
                           svg_num(2 * r), svg_num(r), svg_num(r), svg_num(-2 * r));
    }
}

/// Round tick values covering [lo, hi], about `n` of them.
std::vector<double> ticks(double lo, double hi, int n) {
    if (!(hi > lo)) hi = lo + 1;
    const double raw = (hi - lo) / n, mag = std::pow(10, std::floor(std::log10(raw)));
    double step = mag;
    for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    std::vector<double> out;
    for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
        out.push_back(std::abs(t) < step * 1e-9 ? 0 : t);
    return out;
}

std::string tick_text(double v) {
    std::string s = fmt::format("{:.6g}", v);
    return s;
}

struct Panel {
    double x0, y0, w, h; // plot area, px
    std::string x_label, y_label, title;
    bool max_x, max_y;
};

struct Keys {
    std::map<std::string, int> colour, shape;
};

void draw_panel(SvgWriter& svg, const Panel& pn, const std::vector<PlotPoint>& pts,
                const std::vector<Objective2>& xy, const Keys& keys) {
    double xmin = xy[0].x, xmax = xy[0].x, ymin = xy[0].y, ymax = xy[0].y;
    for (const Objective2& o : xy) {
        xmin = std::min(xmin, o.x), xmax = std::max(xmax, o.x);
        ymin = std::min(ymin, o.y), ymax = std::max(ymax, o.y);
    }
    const double padx = (xmax - xmin) * 0.08 + (xmax == xmin ? std::abs(xmax) * 0.1 + 1 : 0);
    const double pady = (ymax - ymin) * 0.08 + (ymax == ymin ? std::abs(ymax) * 0.1 + 1 : 0);
    xmin -= padx, xmax += padx, ymin -= pady, ymax += pady;
    if (xmin < 0 && xy[0].x >= 0) xmin = std::max(xmin, 0.0);
    if (ymin < 0 && xy[0].y >= 0) ymin = std::max(ymin, 0.0);
    auto X = [&](double v) { return pn.x0 + (v - xmin) / (xmax - xmin) * pn.w; };
    auto Y = [&](double v) { return pn.y0 + pn.h - (v - ymin) / (ymax - ymin) * pn.h; };

    svg.element("text",
                {{"x", svg_num(pn.x0 + pn.w / 2)},
                 {"y", svg_num(pn.y0 - 12)},
                 {"text-anchor", "middle"},
                 {"font-size", "14"},
                 {"font-weight", "bold"}},
                pn.title);
    svg.element("rect", {{"x", svg_num(pn.x0)},
                         {"y", svg_num(pn.y0)},
                         {"width", svg_num(pn.w)},
                         {"height", svg_num(pn.h)},
                         {"fill", "#fcfcfc"},
                         {"stroke", "#444"}});
    for (const double t : ticks(xmin, xmax, 6)) {
        svg.element("line", {{"x1", svg_num(X(t))},
                             {"x2", svg_num(X(t))},
                             {"y1", svg_num(pn.y0)},
                             {"y2", svg_num(pn.y0 + pn.h)},
                             {"stroke", "#e4e4e4"}});
        svg.element("text",
                    {{"x", svg_num(X(t))},
                     {"y", svg_num(pn.y0 + pn.h + 16)},
                     {"text-anchor", "middle"},
                     {"font-size", "11"}},
                    tick_text(t));
    }
    for (const double t : ticks(ymin, ymax, 6)) {
        svg.element("line", {{"x1", svg_num(pn.x0)},
                             {"x2", svg_num(pn.x0 + pn.w)},
                             {"y1", svg_num(Y(t))},
                             {"y2", svg_num(Y(t))},
                             {"stroke", "#e4e4e4"}});
        svg.element("text",
                    {{"x", svg_num(pn.x0 - 6)},
                     {"y", svg_num(Y(t) + 4)},
                     {"text-anchor", "end"},
                     {"font-size", "11"}},
                    tick_text(t));
    }
    svg.element("text",
                {{"x", svg_num(pn.x0 + pn.w / 2)},
                 {"y", svg_num(pn.y0 + pn.h + 36)},
                 {"text-anchor", "middle"},
                 {"font-size", "12"}},
                pn.x_label);
    svg.element(
        "text",
        {{"x", svg_num(pn.x0 - 48)},
         {"y", svg_num(pn.y0 + pn.h / 2)},
         {"text-anchor", "middle"},
         {"font-size", "12"},
         {"transform", fmt::format("rotate(-90 {} {})", svg_num(pn.x0 - 48), svg_num(pn.y0 + pn.h / 2))}},
        pn.y_label);

    const std::vector<bool> front = pareto_front(xy, pn.max_x, pn.max_y);
    // The front as a staircase from its best-x end: each step holds the better y until the next point.
    std::vector<size_t> on;
    for (size_t i = 0; i < xy.size(); ++i)
        if (front[i]) on.push_back(i);
    std::sort(on.begin(), on.end(), [&](size_t a, size_t b) { return xy[a].x < xy[b].x; });
    std::string d;
    for (size_t k = 0; k < on.size(); ++k) {
        const Objective2& o = xy[on[k]];
        if (k == 0)
            d += fmt::format("M{},{}", svg_num(X(o.x)), svg_num(Y(o.y)));
        else // between two front points the better y is the previous one's: across, then to the next
            d += fmt::format("H{}V{}", svg_num(X(o.x)), svg_num(Y(o.y)));
    }
    svg.element("path", {{"class", "front-line"},
                         {"d", d},
                         {"fill", "none"},
                         {"stroke", "#222"},
                         {"stroke-width", "1.5"},
                         {"stroke-dasharray", "5,3"}});
    for (size_t pass = 0; pass < 2; ++pass) // dominated points first, the front's drawn over them
        for (size_t i = 0; i < pts.size(); ++i) {
            if (front[i] != (pass == 1)) continue;
            const double x = X(xy[i].x), y = Y(xy[i].y);
            const char* colour =
                kColours[static_cast<size_t>(keys.colour.at(pts[i].colour_key)) % std::size(kColours)];
            svg.element("path",
                        {{"class", front[i] ? "front" : "dominated"},
                         {"d", marker_path(keys.shape.at(pts[i].shape_key), x, y, front[i] ? 6.5 : 5)},
                         {"fill", colour},
                         {"fill-opacity", front[i] ? "1" : "0.6"},
                         {"stroke", front[i] ? "#000" : "none"},
                         {"stroke-width", "1.6"}},
                        "");
            svg.element("text",
                        {{"x", svg_num(x + 8)},
                         {"y", svg_num(y - 6)},
                         {"font-size", "10"},
                         {"font-weight", front[i] ? "bold" : "normal"},
                         {"fill", "#222"}},
                        std::to_string(pts[i].point));
        }
}

} // namespace

std::vector<PlotPoint> plot_points(const std::vector<Row>& rows) {
    std::vector<PlotPoint> out;
    static const std::regex gamma_re("-g([0-9.]+)-");
    for (const Row& r : rows) {
        if (r.value("status", "") != "ok") continue;
        const auto num = [&](const char* k) {
            return r.contains(k) && r[k].is_number() ? r[k].get<double>() : NAN;
        };
        PlotPoint p{.point = r["point"].get<int>(),
                    .fps = num("fps"),
                    .energy_uJ = num("energy_uJ"),
                    .latency_ms = num("latency_ms"),
                    .l2_peak_bytes = num("l2_peak_bytes"),
                    .colour_key = {},
                    .shape_key = {},
                    .params = {}};
        if (std::isnan(p.fps) || std::isnan(p.energy_uJ) || std::isnan(p.latency_ms) ||
            std::isnan(p.l2_peak_bytes))
            continue;
        const std::string network = r.value("network", "");
        std::smatch m;
        p.colour_key = std::regex_search(network, m, gamma_re) ? "γ " + m[1].str() : network;
        p.shape_key = r["opp"].is_string() ? r["opp"].get<std::string>() : r.value("op_point", "");
        const nlohmann::json params = r.value("params", nlohmann::json::object());
        for (const auto& [name, value] : params.items())
            // A file (a model, an opp file) by its name alone: the folders are the same for every point.
            p.params += fmt::format("{}{}={}", p.params.empty() ? "" : " ", name,
                                    value.is_string()
                                        ? std::filesystem::path(value.get<std::string>()).filename().string()
                                        : value.dump());
        out.push_back(std::move(p));
    }
    return out;
}

std::string sweep_plot_svg(const std::vector<PlotPoint>& pts, const std::string& title) {
    Keys keys;
    std::vector<std::string> colour_order, shape_order;
    {
        std::vector<std::string> c;
        for (const PlotPoint& p : pts)
            c.push_back(p.colour_key);
        std::sort(c.begin(), c.end());
        c.erase(std::unique(c.begin(), c.end()), c.end());
        for (const std::string& k : c)
            keys.colour.emplace(k, static_cast<int>(keys.colour.size())), colour_order.push_back(k);
        for (const PlotPoint& p : pts)
            if (keys.shape.emplace(p.shape_key, static_cast<int>(keys.shape.size())).second)
                shape_order.push_back(p.shape_key);
    }
    constexpr double kPanelW = 520, kPanelH = 380, kLeft = 80, kGap = 110, kTop = 70;
    const double width = kLeft + 2 * kPanelW + kGap + 40;
    // The key of the point numbers: one line each, in two columns.
    const size_t rows_of_key = (pts.size() + 1) / 2;
    const double legend_y = kTop + kPanelH + 60, list_y = legend_y + 40;
    const double height = list_y + 16.0 * static_cast<double>(rows_of_key) + 20;
    SvgWriter svg(static_cast<int>(width), static_cast<int>(height));
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    svg.open("g", {{"font-family", "DejaVu Sans, sans-serif"}});
    svg.element("text",
                {{"x", svg_num(width / 2)}, {"y", "26"}, {"text-anchor", "middle"}, {"font-size", "16"}},
                title);
    if (pts.empty()) {
        svg.element("text",
                    {{"x", svg_num(width / 2)}, {"y", "120"}, {"text-anchor", "middle"}, {"font-size", "14"}},
                    "no point ran: nothing to plot");
        return svg.finish();
    }
    std::vector<Objective2> fe, ll;
    for (const PlotPoint& p : pts) {
        fe.push_back({p.energy_uJ, p.fps});
        ll.push_back({p.l2_peak_bytes / 1024.0, p.latency_ms});
    }
    draw_panel(svg,
               {kLeft, kTop, kPanelW, kPanelH, "energy per inference (µJ)", "throughput (fps)",
                "fps against energy: front = more fps for less energy", false, true},
               pts, fe, keys);
    draw_panel(svg,
               {kLeft + kPanelW + kGap, kTop, kPanelW, kPanelH, "L2 peak, DORY prefetch allocation (KiB)",
                "latency (ms)", "latency against L2 peak: front = both smaller", false, false},
               pts, ll, keys);
    // Legend: colours (gamma), shapes (operating point), the front's marking.
    double x = kLeft;
    for (const std::string& k : colour_order) {
        svg.element("rect", {{"x", svg_num(x)},
                             {"y", svg_num(legend_y - 10)},
                             {"width", "12"},
                             {"height", "12"},
                             {"fill", kColours[static_cast<size_t>(keys.colour[k]) % std::size(kColours)]}});
        svg.element("text", {{"x", svg_num(x + 16)}, {"y", svg_num(legend_y)}, {"font-size", "12"}}, k);
        x += 28 + trace::text_width_px(k, 12);
    }
    x += 20;
    for (const std::string& k : shape_order) {
        svg.element("path", {{"d", marker_path(keys.shape[k], x + 6, legend_y - 4, 5.5)}, {"fill", "#888"}});
        svg.element("text", {{"x", svg_num(x + 16)}, {"y", svg_num(legend_y)}, {"font-size", "12"}}, k);
        x += 28 + trace::text_width_px(k, 12);
    }
    x += 20;
    svg.element("path", {{"d", marker_path(0, x + 6, legend_y - 4, 6.5)},
                         {"fill", "white"},
                         {"stroke", "#000"},
                         {"stroke-width", "1.6"}});
    svg.element("line", {{"x1", svg_num(x + 16)},
                         {"x2", svg_num(x + 40)},
                         {"y1", svg_num(legend_y - 4)},
                         {"y2", svg_num(legend_y - 4)},
                         {"stroke", "#222"},
                         {"stroke-dasharray", "5,3"}});
    svg.element("text", {{"x", svg_num(x + 46)}, {"y", svg_num(legend_y)}, {"font-size", "12"}},
                "on the Pareto front (outlined, bold number)");
    for (size_t i = 0; i < pts.size(); ++i) {
        const double cx = kLeft + (i < rows_of_key ? 0 : kPanelW + kGap);
        const double cy = list_y + 16.0 * static_cast<double>(i % rows_of_key);
        svg.element("text", {{"x", svg_num(cx)}, {"y", svg_num(cy)}, {"font-size", "11"}},
                    fmt::format("{}: {}", pts[i].point,
                                pts[i].params.empty() ? "(the sweep's one point)" : pts[i].params));
    }
    return svg.finish();
}

} // namespace gap8::sweep
