// The figure as a paper needs it: samples as steps over their windows, the last partial window at its true
// power, layers numbered from 0 and coloured by layer in every frame, frames apart, the key's energy and
// power, no title when none is asked for, and the PDF.
#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

#include "sim/trace/pdf_figure.h"
#include "sim/trace/plot_layout.h"
#include "sim/trace/power_channels.h"
#include "sim/trace/power_plot.h"
#include "sim/tracing/run_traces.h"
#include "tests/support/power_series_fixture.h"
#include "tests/support/xml_tree.h"

using namespace gap8::trace;
using gap8::test::all;
using gap8::test::layers;
using gap8::test::Node;
using gap8::test::XmlParser;

namespace {

struct Point {
    double x, y;
};

std::vector<Point> points_of(const Node& polyline) {
    std::vector<Point> out;
    std::stringstream ss(polyline.attrs.at("points"));
    std::string pt;
    while (ss >> pt) {
        size_t comma = pt.find(',');
        out.push_back({std::stod(pt.substr(0, comma)), std::stod(pt.substr(comma + 1))});
    }
    return out;
}

/// A 1 kSps series of `n` windows at `fc_mW` + `cl_mW` (a function of the window), supplies 1.0 V.
template <class Power>
PowerSeries series_of(size_t n, Power power_mW) {
    PowerSeries s;
    s.sample_rate_Hz = 1000;
    s.fc_vdd_V = s.cl_vdd_V = 1.0, s.fc_mhz = 50, s.cl_mhz = 100;
    s.label = "test";
    TraceInfo info;
    info.sample_rate_Hz = 1000;
    double dt = info.sample_period_s();
    for (size_t k = 0; k < n; ++k) {
        auto [fc, cl] = power_mW(k);
        s.fc_J.push_back(fc * 1e-3 * dt), s.cl_J.push_back(cl * 1e-3 * dt);
    }
    s.di1.assign(n, 0), s.di2.assign(n, 0);
    return s;
}

const Node* group(const Node& root, const std::string& cls) {
    for (const Node* g : all(root, "g"))
        if (g->attrs.count("class") && g->attrs.at("class") == cls) return g;
    return nullptr;
}

} // namespace

TEST_CASE("SVG plot: each sample is a step over its window", "[trace][figure]") {
    // 8 windows alternating 3 mW and 1 mW in the FC domain.
    PowerSeries s = series_of(8, [](size_t k) { return std::pair{k % 2 ? 1.0 : 3.0, 0.0}; });
    Node root = XmlParser(plot_svg(power_series_trace(s), nullptr, {})).document();
    auto lines = all(root, "polyline");
    REQUIRE(lines.size() == 3);
    auto fc = points_of(*lines[0]);
    REQUIRE(fc.size() == 16); // two points a window: its start and its end, at its value
    const Node& clip = all(root, "clipPath").at(0)->children.at(0);
    double left = std::stod(clip.attrs.at("x")), width = std::stod(clip.attrs.at("width"));
    CHECK(fc.front().x == Approx(left));
    CHECK(fc.back().x == Approx(left + width).margin(0.01));
    for (size_t k = 0; k < 8; ++k) {
        INFO("window " << k);
        CHECK(fc[2 * k].y == fc[2 * k + 1].y);                                  // flat over the window
        CHECK(fc[2 * k + 1].x - fc[2 * k].x == Approx(width / 8).margin(0.01)); // as wide as the window
        if (k + 1 < 8) {
            CHECK(fc[2 * k + 1].x == fc[2 * k + 2].x); // the next window starts where this one ends
            CHECK(fc[2 * k + 1].y != fc[2 * k + 2].y); // ... at its own value
        }
    }
}

TEST_CASE("SVG plot: a run's last partial window is drawn at its true power, up to the run's end",
          "[trace][figure]") {
    // 10 windows at 5 mW; the run ends a quarter into the last one, whose energy is a quarter window's.
    PowerSeries s = series_of(10, [](size_t) { return std::pair{2.0, 3.0}; });
    TraceInfo info;
    info.sample_rate_Hz = 1000;
    uint64_t period_ps = info.sample_period_ps();
    s.fc_J.back() /= 4, s.cl_J.back() /= 4;
    s.run_end_ps = 9 * period_ps + period_ps / 4;
    Trace t = power_series_trace(s);
    CHECK_THAT(t.info.comment, Catch::Contains("; run_end_ps=" + std::to_string(s.run_end_ps) + "; layers="));
    Node root = XmlParser(plot_svg(t, nullptr, {})).document();
    const Node& clip = all(root, "clipPath").at(0)->children.at(0);
    double left = std::stod(clip.attrs.at("x")), width = std::stod(clip.attrs.at("width"));
    for (const Node* line : all(root, "polyline")) {
        auto p = points_of(*line);
        REQUIRE(p.size() == 20);
        CHECK(p[18].y == Approx(p[0].y).margin(0.01)); // the same power as every other window, not a quarter
        CHECK(p[19].y == Approx(p[0].y).margin(0.01));
        CHECK(p[19].x == Approx(left + width).margin(0.01)); // the time axis ends with the run
        double window_px = p[1].x - p[0].x;
        CHECK(p[19].x - p[18].x == Approx(window_px / 4).margin(0.02)); // a quarter window wide
    }
    // Without the field (an older file), the last window is a whole one at a quarter of the power.
    t.info.comment = "gap8sim run; test; run_samples=10; layers=;markers=toggle";
    Node old = XmlParser(plot_svg(t, nullptr, {})).document();
    auto p = points_of(*all(old, "polyline")[2]);
    CHECK(p[19].y > p[0].y);
    // A run's end outside its last window is refused.
    s.run_end_ps = 9 * period_ps;
    CHECK_THROWS_WITH(power_series_trace(s), Catch::Contains("is not in the last of 10 windows"));
}

TEST_CASE("SVG plot: layers numbered from 0, one colour per layer in every frame, frames apart",
          "[trace][figure]") {
    // Two frames of layers a, b, c (20, 10, 10 windows), 10 windows apart.
    PowerSeries s = series_of(100, [](size_t k) { return std::pair{1.0, 1.0 + (double)(k % 7)}; });
    s.layer_names = {"a", "b", "c"};
    for (uint64_t start : {5u, 55u})
        s.layers.push_back({"a", start, start + 20}), s.layers.push_back({"b", start + 20, start + 30}),
            s.layers.push_back({"c", start + 30, start + 40});
    Node root = XmlParser(plot_svg(power_series_trace(s), nullptr, {})).document();
    auto bands = layers(root);
    REQUIRE(bands.size() == 6);
    std::map<std::string, std::string> fill_of;
    for (size_t i = 0; i < 6; ++i) {
        INFO("band " << i);
        const Node& b = *bands[i];
        CHECK(b.attrs.at("data-number") == std::to_string(i % 3));
        std::string fill = all(b, "rect")[0]->attrs.at("fill");
        auto [it, fresh] = fill_of.emplace(b.attrs.at("data-name"), fill);
        CHECK(it->second == fill); // the same layer, the same colour in both frames
    }
    CHECK(fill_of.size() == 3);
    CHECK(fill_of["a"] != fill_of["b"]);
    CHECK(fill_of["b"] != fill_of["c"]);
    CHECK(fill_of["a"] != fill_of["c"]);
    // One separator, between the first frame's c and the second frame's a.
    const Node* frames = group(root, "frames");
    REQUIRE(frames);
    auto seps = all(*frames, "line");
    REQUIRE(seps.size() == 1);
    auto rect_x = [&](size_t i, bool end) {
        const Node& r = *all(*bands[i], "rect")[0];
        return std::stod(r.attrs.at("x")) + (end ? std::stod(r.attrs.at("width")) : 0);
    };
    double x = std::stod(seps[0]->attrs.at("x1"));
    CHECK(x > rect_x(2, true));
    CHECK(x < rect_x(3, false));
    // The key: the number's colour as a swatch before its text, numbers from 0.
    const Node* key = group(root, "key");
    REQUIRE(key);
    auto swatches = all(*key, "rect");
    auto texts = all(*key, "text");
    REQUIRE(texts.size() == 3);
    REQUIRE(swatches.size() == 3);
    for (size_t i = 0; i < 3; ++i) {
        CHECK_THAT(texts[i]->text,
                   Catch::StartsWith(std::to_string(i) + " " + std::string(1, char('a' + i)) + " "));
        CHECK_THAT(texts[i]->text, Catch::EndsWith(" \u00d72"));
        CHECK(swatches[i]->attrs.at("fill") == fill_of[std::string(1, char('a' + i))]);
    }
}

TEST_CASE("SVG plot: the key gives each layer's time, energy and average power", "[trace][figure]") {
    // a: 100 windows at 10 mW; b: 50 windows at 20 mW; idle 2 mW around them.
    PowerSeries s = series_of(200, [](size_t k) {
        double total = k >= 10 && k < 110 ? 10 : k >= 110 && k < 160 ? 20 : 2;
        return std::pair{total * 0.4, total * 0.6};
    });
    s.layer_names = {"a", "b"};
    s.layers = {{"a", 10, 110}, {"b", 110, 160}};
    Node root = XmlParser(plot_svg(power_series_trace(s), nullptr, {})).document();
    const Node* key = group(root, "key");
    REQUIRE(key);
    auto texts = all(*key, "text");
    REQUIRE(texts.size() == 2);
    // 100 x 1.00352 ms = 100.352 ms at 10 mW: 1.00352 mJ; 50.176 ms at 20 mW: the same energy.
    CHECK(texts[0]->text == "0 a 100 ms, 1 mJ, 10 mW");
    CHECK(texts[1]->text == "1 b 50.2 ms, 1 mJ, 20 mW");
    // A note of the caller's (trace compare's durations) replaces the numbers of its layer only.
    PlotOptions o;
    o.key_notes["b"] = "sim 50.18 ms, meas 51 ms (+1.6 %)";
    Node noted = XmlParser(plot_svg(power_series_trace(s), nullptr, o)).document();
    auto noted_texts = all(*group(noted, "key"), "text");
    CHECK(noted_texts[0]->text == "0 a 100 ms, 1 mJ, 10 mW");
    CHECK(noted_texts[1]->text == "1 b sim 50.18 ms, meas 51 ms (+1.6 %)");
}

TEST_CASE("SVG plot: the file's markers and the run's give the same labels", "[trace][figure]") {
    // power.svg is drawn from the run's layers; trace plot reads them back from DI1/DI2 of the file.
    Trace run = power_series_trace(gap8::test::nine_layer_series());
    Trace file = run;
    file.markers.clear();
    REQUIRE(markers_of(file).size() == 9);
    auto labels = [](const Trace& t) {
        std::vector<std::string> out;
        Node root = XmlParser(plot_svg(t, nullptr, {})).document();
        for (const Node* b : layers(root))
            out.push_back(b->attrs.at("data-number") + " " + b->attrs.at("data-name"));
        return out;
    };
    CHECK(labels(file) == labels(run));
    CHECK(labels(run).front() == "0 first_conv");
}

TEST_CASE("SVG plot: an empty title draws no title, and the column preset's fonts stay legible",
          "[trace][figure]") {
    Trace t = power_series_trace(gap8::test::nine_layer_series());
    PlotOptions o;
    Node root = XmlParser(plot_svg(t, nullptr, o)).document();
    for (const Node* n : all(root, "text"))
        CHECK(n->attrs.count("font-weight") == 0);
    o.title = "a title";
    o.subtitle = "resblock gamma0.125 no by-pass, FC 50 MHz 1.00 V, cluster 100 MHz 1.00 V, 64 kSps";
    o.size = PlotSize::Column;
    o.width_px = kColumnWidth_px, o.height_px = kColumnHeight_px;
    Node col = XmlParser(plot_svg(t, nullptr, o)).document();
    CHECK(col.attrs.at("width") == "336");
    double smallest = 100;
    std::vector<std::string> subtitle; // the lines at the subtitle's font, 14 x 0.8 px
    for (const Node* n : all(col, "text")) {
        if (n->attrs.count("font-size")) smallest = std::min(smallest, std::stod(n->attrs.at("font-size")));
        if (n->attrs.count("fill") && n->attrs.count("font-size") && n->attrs.at("font-size") == "11.2")
            subtitle.push_back(n->text);
    }
    for (const Node* g : all(col, "g"))
        if (g->attrs.count("font-size")) smallest = std::min(smallest, std::stod(g->attrs.at("font-size")));
    CHECK(smallest * 0.75 >= 7.0); // pt at 3.5 in: nothing under 7 pt
    // The subtitle is wider than a column: wrapped after commas at its own font, each line within the figure.
    REQUIRE(subtitle.size() >= 2);
    std::string joined;
    for (const std::string& line : subtitle) {
        CHECK(text_width_px(line, 11.2) <= 336);
        joined += (joined.empty() ? "" : ", ") + line;
    }
    CHECK(joined == o.subtitle);
    const Node& clip = all(col, "clipPath").at(0)->children.at(0);
    CHECK(std::stod(clip.attrs.at("height")) >= 150); // the plot box keeps its height under a long key
}

TEST_CASE("PDF figure: one page of the figure's size, a PDF by its structure", "[trace][figure]") {
    PlotOptions o;
    o.size = PlotSize::Column;
    o.width_px = kColumnWidth_px, o.height_px = kColumnHeight_px;
    o.title = "γ 0.125 <&>";
    std::string svg = plot_svg(power_series_trace(gap8::test::nine_layer_series()), nullptr, o);
    std::string pdf = svg_to_pdf(svg);
    REQUIRE(pdf.size() > 1000);
    CHECK(pdf.compare(0, 5, "%PDF-") == 0);
    CHECK(pdf.find("%%EOF") != std::string::npos);
    std::smatch m;
    std::regex pages(R"(/Type\s*/Pages\b[^>]*?/Count\s+(\d+))");
    REQUIRE(std::regex_search(pdf, m, pages));
    CHECK(m[1] == "1");
    // The page: 336 px = 252 pt wide, as high as the figure.
    int height_px = std::stoi(XmlParser(svg).document().attrs.at("height"));
    std::regex box(R"(/MediaBox\s*\[\s*0\s+0\s+([0-9.]+)\s+([0-9.]+)\s*\])");
    REQUIRE(std::regex_search(pdf, m, box));
    CHECK(std::stod(m[1]) == Approx(252));
    CHECK(std::stod(m[2]) == Approx(height_px * 0.75));
    CHECK(svg_to_pdf(svg) == pdf); // the same figure, the same bytes
    CHECK_THROWS_WITH(svg_to_pdf("<svg"), Catch::StartsWith("PDF: the figure's SVG does not parse"));
    CHECK(figure_format("a/b.PDF", "") == FigureFormat::Pdf);
    CHECK(figure_format("a/b.svg", "") == FigureFormat::Svg);
    CHECK(figure_format("a/b.pdf", "svg") == FigureFormat::Svg);
    CHECK_THROWS_WITH(figure_format("b.svg", "png"), "--format: svg or pdf, not png");
}
