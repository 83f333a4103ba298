// The layer markers of a trace: the default convention (layers = DI1 high intervals) and the toggle
// convention of a run's traces (markers=toggle: every DI1 edge a boundary, gated by the frame pad DI2).
#include <catch2/catch.hpp>

#include <filesystem>

#include "sim/trace/edge_match.h"
#include "sim/trace/power_channels.h"
#include "sim/trace/synthetic_trace.h"
#include "sim/trace/tidy_csv.h"
#include "sim/trace/tidy_csv_reader.h"
#include "tests/support/run_like_trace.h"

using namespace gap8::trace;
using gap8::test::RunLikeSpec;

namespace {

/// A trace of two binary channels, DI1 and DI2, one character ('0'/'1') per sample.
Trace pads(const std::string& di1, const std::string& di2, const std::string& comment) {
    Trace t;
    t.info.channels = {{"DI1", Unit::Binary}, {"DI2", Unit::Binary}};
    t.info.comment = comment;
    for (size_t k = 0; k < di1.size(); ++k)
        t.values.push_back(di1[k] == '1'), t.values.push_back(di2[k] == '1');
    return t;
}

struct Expect {
    std::string name;
    uint64_t first, end;
};

void check(const std::vector<Marker>& got, const std::vector<Expect>& want) {
    REQUIRE(got.size() == want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        INFO("marker " << i);
        CHECK(got[i].name == want[i].name);
        CHECK(got[i].first_sample == want[i].first);
        CHECK(got[i].end_sample == want[i].end);
    }
}

/// The first sample at or after time t (the first that shows a toggle at t).
uint64_t sample_at(double t_s, double dt_s) { return (uint64_t)std::ceil(t_s / dt_s - 1e-9); }

} // namespace

TEST_CASE("marker_names stops at the semicolon after the names", "[trace][markers]") {
    CHECK(marker_names("layers=a,b;markers=toggle") == std::vector<std::string>{"a", "b"});
    CHECK(marker_names("gap8sim run; FC 50 MHz; layers=conv1,dw2,fc3;markers=toggle") ==
          std::vector<std::string>{"conv1", "dw2", "fc3"});
    CHECK(marker_names("no names here").empty());
    CHECK(toggle_markers("x; layers=a;markers=toggle"));
    CHECK_FALSE(toggle_markers("gap8sim synthetic trace; layers=a,b"));
}

TEST_CASE("default convention: layers are the high intervals of DI1, DI2 ignored", "[trace][markers]") {
    check(markers_of(pads("0111001100", "0111111111", "layers=a,b")), {{"a", 1, 4}, {"b", 6, 8}});
    // The same levels under the toggle convention: every edge is a boundary (DI2 high throughout).
    check(markers_of(pads("0111001100", "0111111111", "layers=a,b,c;markers=toggle")),
          {{"a", 1, 4}, {"b", 4, 6}, {"c", 6, 8}});
    // trace synth keeps its layers (high intervals, 3 of them).
    Trace synth = synthetic_trace({});
    auto m = markers_of(synth);
    REQUIRE(m.size() == 3);
    for (size_t i = 0; i < m.size(); ++i)
        CHECK(synth.row(m[i].first_sample)[synth.info.find("DI1")] == 1);
}

TEST_CASE("toggle convention with frames: N + 1 edges per frame, edges outside frames do not count",
          "[trace][markers]") {
    const char* names = "layers=a,b,c;markers=toggle";
    // One frame: DI2 high 1..8; the last edge (sample 9) is where DI2 falls: inside.
    check(markers_of(pads("0011100110", "0111111110", names)), {{"a", 2, 5}, {"b", 5, 7}, {"c", 7, 9}});
    // Edges before the first frame (samples 1, 2) are dropped; a layer the frame leaves open is dropped.
    check(markers_of(pads("0100011100", "0001111110", "layers=a,b;markers=toggle")), {{"a", 5, 8}});
    // Two frames: names restart per frame; the time between frames is no layer.
    check(markers_of(pads("0011001100110011000", "0111110001111110000", "layers=a,b;markers=toggle")),
          {{"a", 2, 4}, {"b", 4, 6}, {"a", 10, 12}, {"b", 12, 14}});
    // More edges in a frame than names + 1: the extra intervals are L<n>.
    check(markers_of(pads("001100110", "011111110", "layers=a;markers=toggle")),
          {{"a", 2, 4}, {"L2", 4, 6}, {"L3", 6, 8}});
}

TEST_CASE("toggle convention without DI2: groups of N + 1 edges, or consecutive pairs without names",
          "[trace][markers]") {
    check(markers_of(pads("0011001100110", "0000000000000", "layers=a,b;markers=toggle")),
          {{"a", 2, 4}, {"b", 4, 6}, {"a", 8, 10}, {"b", 10, 12}});
    // No names: every pair of consecutive edges is a layer; nothing after the last edge.
    check(markers_of(pads("0011100110", "0000000000", "markers=toggle")),
          {{"L1", 2, 5}, {"L2", 5, 7}, {"L3", 7, 9}});
}

TEST_CASE("toggle convention on a run-like trace: 9 layers of unequal lengths, 1 and 2 frames",
          "[trace][markers]") {
    for (int frames : {1, 2}) {
        RunLikeSpec spec;
        spec.frames = frames;
        Trace t = gap8::test::run_like_trace(spec);
        auto m = markers_of(t);
        auto edges = gap8::test::run_like_edges_s(spec);
        double dt = t.info.sample_period_s();
        REQUIRE(m.size() == 9 * (size_t)frames);
        for (size_t i = 0; i < m.size(); ++i) {
            INFO("frames " << frames << " layer " << i);
            size_t f = i / 9, l = i % 9;
            CHECK(m[i].name == spec.names[l]);
            CHECK(m[i].first_sample == sample_at(edges[f * 10 + l], dt));
            CHECK(m[i].end_sample == sample_at(edges[f * 10 + l + 1], dt));
        }
        // The streaming tracker (the tidy CSV's layer column) agrees with markers_of.
        std::string path = (std::filesystem::temp_directory_path() / "gap8_toggle_markers.csv").string();
        TidyCsvWriter w(path, t.info);
        for (size_t r = 0; r < t.rows(); ++r)
            w.add_row(t.row(r));
        w.finish();
        TidyCsvReader reader(path);
        read_all(reader);
        auto back = reader.file_markers();
        REQUIRE(back.size() == m.size());
        for (size_t i = 0; i < m.size(); ++i) {
            CHECK(back[i].name == m[i].name);
            CHECK(back[i].first_sample == m[i].first_sample);
            CHECK(back[i].end_sample == m[i].end_sample);
        }
    }
}

TEST_CASE("markers=: the convention from the comment, else the fallback (--markers), else level",
          "[trace][markers]") {
    CHECK(comment_convention("x; markers=toggle") == MarkerConvention::Toggle);
    CHECK(comment_convention("x; markers=toggle,groups=3:2") == MarkerConvention::Toggle);
    CHECK(comment_convention("markers=level; y") == MarkerConvention::Level);
    CHECK_FALSE(comment_convention("layers=a,b"));
    CHECK_FALSE(comment_convention("markers=sideways"));
    CHECK(parse_convention("level") == MarkerConvention::Level);
    CHECK_THROWS_WITH(parse_convention("edge"), Catch::Contains("toggle or level"));
    // The same levels read by both conventions: the comment's wins over the fallback.
    Trace t = pads("0111001100", "0111111111", "layers=a,b,c");
    check(markers_of(t), {{"a", 1, 4}, {"b", 6, 8}});
    check(markers_of(t, MarkerConvention::Toggle), {{"a", 1, 4}, {"b", 4, 6}, {"c", 6, 8}});
    t.info.comment += ";markers=level";
    check(markers_of(t, MarkerConvention::Toggle), {{"a", 1, 4}, {"b", 6, 8}});
}

TEST_CASE("DI1 already high in sample 0 is an edge at 0, for the markers and for compare's edges",
          "[trace][markers]") {
    Trace t = pads("1110011000", "1111111110", "layers=a,b,c;markers=toggle");
    check(markers_of(t), {{"a", 0, 3}, {"b", 3, 5}, {"c", 5, 7}});
    CHECK(di1_edges(t, false) == std::vector<uint64_t>{0, 3, 5, 7});
    CHECK(di1_edges(t, true) == std::vector<uint64_t>{0, 3, 5, 7});
}

TEST_CASE("edge groups: a sample that holds several boundaries gives layers without a sample of their own",
          "[trace][markers]") {
    // Layers a [1,3), b [3,3), c [3,6): edges 1, 3, 3, 6. Two edges in sample 3 cancel: DI1 shows 1 and 6.
    std::vector<Marker> layers{{"a", 1, 3}, {"b", 3, 3}, {"c", 3, 6}};
    std::string field = edge_groups_field(layers, 3);
    CHECK(field == "groups=3:2");
    EdgeGroups g = edge_groups("layers=a,b,c;markers=toggle," + field);
    CHECK(g.complete);
    CHECK(g.count == std::map<uint64_t, uint32_t>{{3, 2}});
    Trace t = pads("01111100", "01111110", "layers=a,b,c;markers=toggle," + field);
    check(markers_of(t), {{"a", 1, 3}, {"b", 3, 3}, {"c", 3, 6}});
    // Without the field, DI1 alone: one long layer, misnamed.
    check(markers_of(pads("01111100", "01111110", "layers=a,b,c;markers=toggle")), {{"a", 1, 6}});
    // Three edges in one sample: DI1 shows one; b and c are empty, d follows.
    std::vector<Marker> four{{"a", 1, 3}, {"b", 3, 3}, {"c", 3, 3}, {"d", 3, 5}};
    std::string f4 = edge_groups_field(four, 4);
    CHECK(f4 == "groups=3:3");
    check(markers_of(pads("0110011", "0111110", "layers=a,b,c,d;markers=toggle," + f4)),
          {{"a", 1, 3}, {"b", 3, 3}, {"c", 3, 3}, {"d", 3, 5}});
    // Two frames: the first and the last edges of each frame are separate even in one sample.
    std::vector<Marker> two{{"a", 1, 2}, {"b", 2, 2}, {"a", 2, 3}, {"b", 3, 4}};
    CHECK(edge_groups_field(two, 2) == "groups=2:3");
    // Every edge in a sample of its own: no field; an unreadable one is ignored (DI1 alone).
    CHECK(edge_groups_field({{"a", 1, 3}, {"b", 3, 5}}, 2).empty());
    CHECK_FALSE(edge_groups("markers=toggle,groups=3:x").complete);
    CHECK_FALSE(edge_groups("markers=toggle,groups=overflow").complete);
}

TEST_CASE("edge groups on a run-like trace at 1 kSps: markers_of gives every layer where the model has it",
          "[trace][markers]") {
    RunLikeSpec spec;
    spec.rate_Hz = 1000;
    spec.layer_ms = {4.1, 0.3, 7.9, 3.3, 0.4, 0.2, 6.4, 3.7, 4.9}; // pool1, conv4, add5 shorter than a sample
    Trace t = gap8::test::run_like_trace(spec);
    CHECK(t.info.comment.find(",groups=") != std::string::npos);
    auto m = markers_of(t);
    auto edges = gap8::test::run_like_edges_s(spec);
    double dt = t.info.sample_period_s();
    REQUIRE(m.size() == 9);
    for (size_t l = 0; l < 9; ++l) {
        INFO("layer " << l);
        CHECK(m[l].name == spec.names[l]);
        CHECK(m[l].first_sample == sample_at(edges[l], dt));
        CHECK(m[l].end_sample == sample_at(edges[l + 1], dt));
    }
}
