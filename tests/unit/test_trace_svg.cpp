// The SVG plot: well-formed XML (checked by a small recursive-descent parser below), one labelled band
// per marker, the series, axes with units, a legend; the overlay.
#include <catch2/catch.hpp>

#include <map>
#include <sstream>

#include "sim/trace/plot_layout.h"
#include "sim/trace/power_channels.h"
#include "sim/trace/power_plot.h"
#include "sim/trace/svg_writer.h"
#include "sim/trace/synthetic_trace.h"
#include "sim/tracing/run_traces.h"
#include "tests/support/power_series_fixture.h"
#include "tests/support/xml_tree.h"

using namespace gap8::trace;

using gap8::test::all;
using gap8::test::layers;
using gap8::test::Node;
using gap8::test::XmlParser;

TEST_CASE("XML checker rejects what is not well-formed", "[trace]") {
    for (const char* bad :
         {"<a>", "<a></b>", "<a x=\"1\" x=\"2\"/>", "<a>&nbsp;</a>", "<a/><b/>", "<a x=1/>"}) {
        INFO(bad);
        CHECK_THROWS(XmlParser(bad).document());
    }
    CHECK(XmlParser("<?xml version=\"1.0\"?>\n<a x=\"&lt;\"><b/>t&amp;</a>").document().children.size() == 1);
}

TEST_CASE("SVG writer escapes text and attributes", "[trace]") {
    SvgWriter w(100, 50);
    w.element("text", {{"data-name", "a\"<b>&'"}}, "x < y & z");
    Node root = XmlParser(w.finish()).document();
    REQUIRE(root.children.size() == 1);
    CHECK(root.children[0].attrs.at("data-name") == "a\"<b>&'");
    CHECK(root.children[0].text == "x < y & z");
}

TEST_CASE("SVG plot: well-formed, one labelled band per layer, series, axes, legend", "[trace]") {
    SyntheticSpec spec;
    spec.layers = {"conv1", "dw2 <&>", "fc3"};
    Trace t = synthetic_trace(spec);
    t.markers = markers_of(t);
    REQUIRE(t.markers.size() == 3);
    PlotOptions o;
    o.title = "synthetic";
    std::string svg = plot_svg(t, nullptr, o);
    Node root = XmlParser(svg).document();
    CHECK(root.tag == "svg");
    CHECK(root.attrs.at("viewBox") == "0 0 960 540");
    auto bands = layers(root);
    REQUIRE(bands.size() == 3);
    for (size_t i = 0; i < 3; ++i) {
        CHECK(bands[i]->attrs.at("data-name") == spec.layers[i]);
        auto rects = all(*bands[i], "rect");
        auto texts = all(*bands[i], "text");
        REQUIRE(rects.size() == 1);
        REQUIRE(texts.size() == 1);
        CHECK(texts[0]->text == spec.layers[i]);
        CHECK(std::stod(rects[0]->attrs.at("width")) > 10);
    }
    // FC power, cluster power, total power.
    CHECK(all(root, "polyline").size() == 3);
    std::string texts;
    for (const Node* n : all(root, "text"))
        texts += n->text + "|";
    CHECK_THAT(texts, Catch::Contains("time (s)"));
    CHECK_THAT(texts, Catch::Contains("power (mW)"));
    CHECK_THAT(texts, Catch::Contains("FC power|"));
    CHECK_THAT(texts, Catch::Contains("cluster power|"));
    CHECK_THAT(texts, Catch::Contains("total power|"));
}

TEST_CASE("SVG plot with an overlay: dashed second trace, both in the legend", "[trace]") {
    Trace a = synthetic_trace({});
    SyntheticSpec slower;
    slower.samples = 4000;
    slower.vdd_V = 1.0;
    Trace b = synthetic_trace(slower);
    a.markers = markers_of(a);
    PlotOptions o;
    o.main_name = "sim";
    o.overlay_name = "measured";
    Node root = XmlParser(plot_svg(a, &b, o)).document();
    auto lines = all(root, "polyline");
    REQUIRE(lines.size() == 6);
    CHECK(lines[5]->attrs.count("stroke-dasharray") == 1);
    CHECK(lines[0]->attrs.count("stroke-dasharray") == 0);
    std::string texts;
    for (const Node* n : all(root, "text"))
        texts += n->text + "|";
    CHECK_THAT(texts, Catch::Contains("FC power (measured)"));
    CHECK_THAT(texts, Catch::Contains("total power (sim)"));
    CHECK(layers(root).size() == 3);
}

TEST_CASE("SVG plot of a long trace stays small (min/max envelope per pixel)", "[trace]") {
    SyntheticSpec spec;
    spec.samples = 200000;
    spec.block_size = 1000;
    Trace t = synthetic_trace(spec);
    std::string svg = plot_svg(t, nullptr, {});
    CHECK(svg.size() < 300000);
    CHECK_NOTHROW(XmlParser(svg).document());
}

namespace {

/// The x coordinates of a polyline's points.
std::vector<double> xs_of(const Node& polyline) {
    std::vector<double> xs;
    std::stringstream ss(polyline.attrs.at("points"));
    std::string pt;
    while (ss >> pt)
        xs.push_back(std::stod(pt.substr(0, pt.find(','))));
    return xs;
}

struct Box {
    double x, y, w, h;
};
std::vector<Box> plot_boxes(const Node& root) {
    std::vector<Box> out;
    for (const Node* c : all(root, "clipPath")) {
        const Node& r = c->children.at(0);
        out.push_back({std::stod(r.attrs.at("x")), std::stod(r.attrs.at("y")), std::stod(r.attrs.at("width")),
                       std::stod(r.attrs.at("height"))});
    }
    return out;
}

std::string all_text(const Node& root) {
    std::string texts;
    for (const Node* n : all(root, "text"))
        texts += n->text + "|";
    return texts;
}

/// Checks that no two texts of `labels` at the same height overlap (by the plot's own width estimate).
void check_no_overlap(const std::vector<const Node*>& labels) {
    for (size_t i = 0; i < labels.size(); ++i)
        for (size_t j = i + 1; j < labels.size(); ++j) {
            const Node &a = *labels[i], &b = *labels[j];
            if (a.attrs.at("y") != b.attrs.at("y")) continue;
            double ax = std::stod(a.attrs.at("x")), bx = std::stod(b.attrs.at("x"));
            double half = (text_width_px(a.text, 12) + text_width_px(b.text, 12)) / 2;
            INFO(a.text << " at " << ax << " and " << b.text << " at " << bx);
            CHECK(std::fabs(ax - bx) >= half);
        }
}

} // namespace

TEST_CASE("band labels: names where they fit, numbers elsewhere, never overlapping", "[trace]") {
    std::vector<Band> bands{{0, 600, "first_conv", 1}};
    for (int i = 0; i < 8; ++i)
        bands.push_back({600 + 20.0 * i, 620 + 20.0 * i, "B" + std::to_string(i) + ".conv", i + 2});
    auto labels = place_band_labels(bands, 0, 760, 3, 12);
    REQUIRE(labels.size() == 9);
    CHECK(labels[0].text == "first_conv");
    CHECK(labels[0].row == 0);
    CHECK_FALSE(labels[0].leader);
    for (size_t i = 1; i < 9; ++i) {
        CHECK(labels[i].text == std::to_string(i + 1));
        CHECK(labels[i].leader);
        CHECK(labels[i].row == 0); // 20 px bands hold a one-digit number each
    }
    // 40 bands of 2 px: three rows cannot hold all their numbers; those placed do not overlap.
    std::vector<Band> thin;
    for (int i = 0; i < 40; ++i)
        thin.push_back({2.0 * i, 2.0 * i + 2, "layer", i + 1});
    auto some = place_band_labels(thin, 0, 80, 3, 12);
    CHECK(some.size() < 40);
    CHECK(some.size() >= 3);
    for (size_t i = 0; i < some.size(); ++i) {
        CHECK(some[i].row < 3);
        CHECK(some[i].x - text_width_px(some[i].text, 12) / 2 >= 0);
        for (size_t j = i + 1; j < some.size(); ++j)
            if (some[i].row == some[j].row)
                CHECK(std::fabs(some[i].x - some[j].x) >=
                      (text_width_px(some[i].text, 12) + text_width_px(some[j].text, 12)) / 2);
    }
}

TEST_CASE("SVG plot of nine unequal layers: title with the operating point, labels apart, a key", "[trace]") {
    PowerSeries s = gap8::test::nine_layer_series();
    PlotOptions o;
    o.title = "Tiny-PULP-Dronet \u03b3 0.125, no by-pass";
    o.subtitle = operating_point_text(s);
    Node root = XmlParser(plot_svg(power_series_trace(s), nullptr, o)).document();
    CHECK(root.attrs.at("viewBox") == "0 0 960 540");
    std::string texts = all_text(root);
    CHECK_THAT(texts, Catch::Contains(o.title + "|"));
    CHECK_THAT(texts, Catch::Contains("FC 50 MHz 1.00 V, cluster 100 MHz 1.00 V|"));
    CHECK_THAT(texts, Catch::Contains("time (ms)|"));
    CHECK_THAT(texts, Catch::Contains("power (mW)|"));
    for (const char* legend : {"FC power|", "cluster power|", "total power|"})
        CHECK_THAT(texts, Catch::Contains(legend));

    auto bands = layers(root);
    REQUIRE(bands.size() == 9);
    std::vector<const Node*> labels;
    int named = 0;
    for (size_t i = 0; i < 9; ++i) {
        CHECK(bands[i]->attrs.at("data-name") == s.layer_names[i]);
        CHECK(bands[i]->attrs.at("data-number") == std::to_string(i)); // from 0, as the run's table
        auto t = all(*bands[i], "text");
        REQUIRE(t.size() == 1); // every band is labelled here: by its name or its number
        // The name where it fits inside the band (3 px either side), else the number.
        double band_px = std::stod(all(*bands[i], "rect")[0]->attrs.at("width"));
        bool fits = text_width_px(s.layer_names[i], 12) + 6 <= band_px;
        CHECK(t[0]->text == (fits ? s.layer_names[i] : std::to_string(i)));
        named += fits;
        labels.push_back(t[0]);
    }
    check_no_overlap(labels);
    CHECK(all(*bands[0], "text")[0]->text == "first_conv");
    CHECK(named < 9); // the narrow ones are numbered

    // The key lists every layer by number and name, with its time, energy and power.
    const Node* key = nullptr;
    for (const Node* g : all(root, "g"))
        if (g->attrs.count("class") && g->attrs.at("class") == "key") key = g;
    REQUIRE(key);
    auto entries = all(*key, "text");
    REQUIRE(entries.size() == 9);
    CHECK_THAT(entries[0]->text, Catch::StartsWith("0 first_conv "));
    CHECK_THAT(entries[8]->text, Catch::StartsWith("8 fc "));
    CHECK_THAT(entries[8]->text, Catch::EndsWith(" mW"));
    check_no_overlap(entries);
}

TEST_CASE("SVG side by side: two panels on the same power axis, each titled", "[trace]") {
    PowerSeries ee = gap8::test::nine_layer_series();
    PowerSeries mp = gap8::test::nine_layer_series(64000, 1500);
    mp.fc_vdd_V = mp.cl_vdd_V = 1.2, mp.fc_mhz = 250, mp.cl_mhz = 175;
    for (size_t k = 0; k < mp.samples(); ++k)
        mp.fc_J[k] *= 2.5, mp.cl_J[k] *= 2.5; // more power, less time
    Trace a = power_series_trace(ee), b = power_series_trace(mp);
    PlotOptions o;
    o.width_px = 1440;
    std::string svg = plot_side_by_side_svg(a, panel_title(a, "ee.rld"), b, panel_title(b, "mp.rld"), o);
    Node root = XmlParser(svg).document();
    auto boxes = plot_boxes(root);
    REQUIRE(boxes.size() == 2);
    CHECK(boxes[0].x + boxes[0].w < boxes[1].x);
    CHECK(boxes[0].y == boxes[1].y);
    CHECK(boxes[0].h == boxes[1].h);
    std::string texts = all_text(root);
    CHECK_THAT(texts, Catch::Contains("ee.rld|"));
    CHECK_THAT(texts, Catch::Contains("mp.rld|"));
    CHECK_THAT(texts,
               Catch::Contains("resblock gamma0.125 no by-pass, FC 50 MHz 1.00 V, cluster 100 MHz 1.00 V|"));
    CHECK_THAT(texts,
               Catch::Contains("resblock gamma0.125 no by-pass, FC 250 MHz 1.20 V, cluster 175 MHz 1.20 V|"));
    CHECK(layers(root).size() == 18);

    // The same power axis: both panels have the same tick labels, up to above the larger trace's peak.
    auto axes = std::vector<const Node*>{};
    for (const Node* g : all(root, "g"))
        if (g->attrs.count("class") && g->attrs.at("class") == "axes") axes.push_back(g);
    REQUIRE(axes.size() == 2);
    auto y_ticks = [](const Node* g) {
        std::vector<std::string> out;
        for (const Node* t : all(*g, "text"))
            if (t->attrs.count("text-anchor") && t->attrs.at("text-anchor") == "end") out.push_back(t->text);
        return out;
    };
    CHECK(y_ticks(axes[0]) == y_ticks(axes[1]));
    double peak_mW = 0;
    for (size_t k = 0; k < mp.samples(); ++k)
        peak_mW = std::max(peak_mW, (mp.fc_J[k] + mp.cl_J[k]) / b.info.sample_period_s() * 1e3);
    CHECK(std::stod(y_ticks(axes[0]).back()) >= peak_mW);
    CHECK_THAT(all_text(*axes[0]), Catch::Contains("power (mW)"));
    CHECK_THAT(all_text(*axes[1]), !Catch::Contains("power (mW)")); // the axis is named once, on the left

    // Each panel's series stay in its box: A's on the left, B's on the right, each over its own time.
    auto lines = all(root, "polyline");
    REQUIRE(lines.size() == 6);
    for (size_t i = 0; i < 6; ++i) {
        const Box& box = boxes[i / 3];
        auto xs = xs_of(*lines[i]);
        CHECK(*std::min_element(xs.begin(), xs.end()) >= box.x - 0.01);
        CHECK(*std::max_element(xs.begin(), xs.end()) <= box.x + box.w + 0.01);
    }
}

TEST_CASE("SVG overlay of traces of different durations and rates: each at its own spacing", "[trace]") {
    SyntheticSpec slow; // 3000 samples at 1 kSps: 3.01 s
    SyntheticSpec fast;
    fast.sample_rate_Hz = 64000, fast.block_size = 64000, fast.samples = 64000; // 1.0035 s
    Trace a = synthetic_trace(slow), b = synthetic_trace(fast);
    Node root = XmlParser(plot_svg(a, &b, {})).document();
    auto box = plot_boxes(root).at(0);
    auto lines = all(root, "polyline");
    REQUIRE(lines.size() == 6);
    double px_per_s = box.w / (3000 * a.info.sample_period_s());
    auto last_x = [](const Node* l) {
        auto xs = xs_of(*l);
        return *std::max_element(xs.begin(), xs.end());
    };
    // Each sample is a step over its window: the last point drawn is the end of the last window (of the
    // last envelope column: its last sample's end), to within the SVG's 0.01 px.
    double a_end = box.x + 3000 * a.info.sample_period_s() * px_per_s;
    CHECK(a_end == Approx(box.x + box.w));
    CHECK(last_x(lines[0]) == Approx(a_end).margin(0.01));
    double b_end = box.x + 64000 * b.info.sample_period_s() * px_per_s;
    CHECK(last_x(lines[5]) == Approx(b_end).margin(0.01));
    CHECK(last_x(lines[5]) < box.x + box.w / 2);
}

TEST_CASE("SVG of a run's files: the padding of the last block (after run_samples) is not drawn", "[trace]") {
    Trace run = power_series_trace(gap8::test::nine_layer_series(64000, 10000)); // 1.6 blocks of 6400
    Trace padded = run;
    pad_to_full_blocks(padded);
    REQUIRE(padded.rows() > run.rows());
    PlotOptions o;
    o.title = "run";
    CHECK(plot_svg(padded, nullptr, o) == plot_svg(run, nullptr, o));
    padded.info.comment = "no run_samples field";
    CHECK(plot_svg(padded, nullptr, o) != plot_svg(run, nullptr, o));
}
