// sim/regress: tolerances at their boundary, the comparison, the baseline's reader and JUnit's counts.
#include <catch2/catch.hpp>

#include <string>

#include "sim/regress/baseline.h"
#include "sim/regress/compare.h"
#include "sim/regress/junit.h"
#include "sim/regress/metrics.h"
#include "sim/regress/tolerance.h"

using namespace gap8::regress;

namespace {

constexpr std::size_t kCluster = 0, kFc = 1, kEnergy = 4;

/// A baseline document of one run with one layer of every metric.
nlohmann::json one_run_doc() {
    return nlohmann::json::parse(R"({
      "format": "gap8sim regress baseline", "version": 1,
      "gap8sim": {"version": "0.1.0", "commit": "abc1234"},
      "metrics": ["cluster_cycles", "fc_cycles", "dma_bytes", "l3_bytes", "energy_uJ"],
      "runs": [{"name": "tiny", "run_file": "tiny.yaml", "sha256": "00", "inputs": [], "network": "n",
                "layers": [{"frame": 1, "layer": "00_ConvBNRelu0", "cluster_cycles": 1000, "fc_cycles": 2000,
                            "dma_bytes": 64, "l3_bytes": 0, "energy_uJ": 1.5}]}]})");
}

std::string parse_error(const nlohmann::json& doc) {
    try {
        parse_baseline(doc, "b.json");
    } catch (const BaselineError& e) {
        return e.what();
    }
    return "(no error)";
}

LayerRecord layer(const char* name, double cluster, double energy = 1.0) {
    LayerRecord l;
    l.layer = name;
    l.values = {cluster, 2 * cluster, 64, 0, energy};
    return l;
}

} // namespace

TEST_CASE("regress tolerance: exact by default for counts, 0.1 % for energy", "[regress]") {
    const Tolerances t;
    CHECK(t.within(kCluster, 1000, 1000));
    CHECK_FALSE(t.within(kCluster, 1000, 1001));
    CHECK(t.within(kEnergy, 100.0, 100.1));
    CHECK_FALSE(t.within(kEnergy, 100.0, 100.1001));
}

TEST_CASE("regress tolerance: a percentage passes at its bound and fails one past it", "[regress]") {
    Tolerances t;
    t.set("cluster_cycles=2");
    CHECK(t.within(kCluster, 1000, 1020));
    CHECK(t.within(kCluster, 1000, 980));
    CHECK_FALSE(t.within(kCluster, 1000, 1021));
    CHECK_FALSE(t.within(kCluster, 1000, 979));
    CHECK_FALSE(t.within(kFc, 1000, 1001)); // the others keep theirs
    t.set("fc_cycles=0.5%");
    CHECK(t.within(kFc, 1000, 1005));
    CHECK_FALSE(t.within(kCluster, 0, 1)); // nothing moves from 0 within a percentage
}

TEST_CASE("regress tolerance: unknown metrics and bad percentages are refused", "[regress]") {
    Tolerances t;
    CHECK_THROWS_WITH(t.set("cluster_cycle=2"), Catch::Contains("unknown metric 'cluster_cycle'") &&
                                                    Catch::Contains("did you mean cluster_cycles?"));
    CHECK_THROWS_WITH(t.set("energy=1"), Catch::Contains("did you mean energy_uJ?"));
    CHECK_THROWS_WITH(t.set("cluster_cycles"), Catch::Contains("expected METRIC=PCT"));
    CHECK_THROWS_WITH(t.set("cluster_cycles=-1"), Catch::Contains("0 to 100"));
    CHECK_THROWS_WITH(t.set("cluster_cycles=2x"), Catch::Contains("0 to 100"));
    CHECK_THROWS_WITH(t.set("cluster_cycles="), Catch::Contains("0 to 100"));
}

TEST_CASE("regress baseline: round trip through JSON", "[regress]") {
    const Baseline b = parse_baseline(one_run_doc(), "b.json");
    REQUIRE(b.runs.size() == 1);
    CHECK(b.metrics.size() == kMetricCount);
    CHECK(*b.runs[0].layers[0].values[kCluster] == 1000);
    CHECK(*b.runs[0].layers[0].values[kEnergy] == 1.5);
    const nlohmann::json again = nlohmann::json::parse(baseline_json(b).dump());
    CHECK(again == one_run_doc());
}

TEST_CASE("regress baseline: a bad file is an error naming the file and the JSON path", "[regress]") {
    nlohmann::json doc = one_run_doc();
    doc["version"] = 2;
    CHECK_THAT(parse_error(doc), Catch::Contains("b.json: version: 2: this gap8sim reads version 1"));
    doc = one_run_doc();
    doc.erase("format");
    CHECK_THAT(parse_error(doc), Catch::Contains("b.json: not a gap8sim regress baseline"));
    doc = one_run_doc();
    doc["runs"][0]["layers"][0].erase("fc_cycles");
    CHECK_THAT(parse_error(doc), Catch::Contains("b.json: runs[0].layers[0].fc_cycles: missing"));
    doc = one_run_doc();
    doc["runs"][0]["layers"][0]["cluster_cycles"] = "many";
    CHECK_THAT(
        parse_error(doc),
        Catch::Contains("runs[0].layers[0].cluster_cycles: expected a non-negative integer, got \"many\""));
    doc = one_run_doc();
    doc["runs"][0]["sha"] = "x";
    CHECK_THAT(parse_error(doc), Catch::Contains("runs[0].sha: unknown field"));
    doc = one_run_doc();
    doc["metrics"] = {"cluster_cycles", "cycles"};
    CHECK_THAT(parse_error(doc), Catch::Contains("metrics[1]: unknown metric 'cycles'"));
    doc = one_run_doc();
    doc["runs"][0]["layers"].push_back(doc["runs"][0]["layers"][0]);
    CHECK_THAT(parse_error(doc), Catch::Contains("runs[0].layers[1]: layer 00_ConvBNRelu0 twice"));
}

TEST_CASE("regress baseline: no runs, or a run without layers, would pass vacuously", "[regress]") {
    nlohmann::json doc = one_run_doc();
    doc["runs"] = nlohmann::json::array();
    CHECK_THAT(parse_error(doc), Catch::Contains("runs: no runs"));
    doc = one_run_doc();
    doc["runs"][0]["layers"] = nlohmann::json::array();
    CHECK_THAT(parse_error(doc), Catch::Contains("runs[0].layers: no layers"));
    doc = one_run_doc();
    doc["metrics"] = nlohmann::json::array();
    CHECK_THAT(parse_error(doc), Catch::Contains("metrics: no metrics"));
}

TEST_CASE("regress read_baseline: a file that is not JSON names the file and the parser's position",
          "[regress]") {
    CHECK_THROWS_WITH(read_baseline(GAP8SIM_SOURCE_DIR "/README.md"),
                      Catch::Contains("README.md: not JSON (") && Catch::Contains("parse error"));
    CHECK_THROWS_WITH(read_baseline("/nonexistent/b.json"),
                      Catch::Contains("/nonexistent/b.json: cannot open"));
}

TEST_CASE("regress compare: moves beyond and within the tolerance, layers gone and new", "[regress]") {
    RunRecord base;
    base.name = "tiny";
    base.layers = {layer("00_A", 1000), layer("01_B", 500), layer("02_C", 100)};
    const std::vector<std::size_t> metrics = {kCluster, kEnergy};
    Tolerances t;
    t.set("cluster_cycles=1");
    const RunComparison c =
        compare_run(base, {layer("00_A", 1010), layer("01_B", 506), layer("03_D", 7)}, metrics, t);
    REQUIRE(c.layers.size() == 4);
    CHECK_FALSE(c.layers[0].failed()); // +1 %: at the bound
    REQUIRE(c.layers[0].moves.size() == 1);
    CHECK_FALSE(c.layers[0].moves[0].beyond);
    CHECK(c.layers[1].failed()); // +1.2 %
    CHECK(c.layers[2].presence == LayerComparison::Presence::Missing);
    CHECK(c.layers[3].presence == LayerComparison::Presence::New);
    CHECK(c.failed_layers() == 3);
    CHECK(c.values_compared == 4); // two layers in both, two metrics
    const std::string text = failure_text(c, t);
    CHECK_THAT(text, Catch::Contains("tiny 01_B: cluster_cycles 500 -> 506 (+6, +1.2 %; tolerance 1 %)"));
    CHECK_THAT(text, Catch::Contains("tiny 02_C: in the baseline, not in this run"));
    CHECK_THAT(text, Catch::Contains("tiny 03_D: in this run, not in the baseline"));
    CHECK_THAT(text, !Catch::Contains("00_A"));
}

TEST_CASE("regress compare: only the baseline's metrics are compared", "[regress]") {
    RunRecord base;
    base.name = "tiny";
    base.layers = {layer("00_A", 1000)};
    const RunComparison c = compare_run(base, {layer("00_A", 1000, 9.0)}, {kCluster}, Tolerances());
    CHECK_FALSE(c.failed());
    CHECK(c.values_compared == 1);
}

TEST_CASE("regress junit: a testsuite per run, a testcase per layer, failures and errors counted",
          "[regress]") {
    RunRecord base;
    base.name = "a<b";
    base.layers = {layer("00_A", 1000), layer("01_B", 500)};
    const Tolerances t;
    std::vector<RunComparison> runs = {
        compare_run(base, {layer("00_A", 1000), layer("01_B", 501)}, {kCluster}, t)};
    runs.push_back({"broken", "the run ended early (fault) & more", {}, 0, 0});
    const std::string xml = junit_xml(runs, t, "check b.json");
    CHECK_THAT(xml,
               Catch::Contains("<testsuites name=\"check b.json\" tests=\"3\" failures=\"1\" errors=\"1\""));
    CHECK_THAT(xml, Catch::Contains("<testsuite name=\"a&lt;b\" tests=\"2\" failures=\"1\" errors=\"0\""));
    CHECK_THAT(xml, Catch::Contains("<testcase classname=\"a&lt;b\" name=\"00_A\"/>"));
    CHECK_THAT(xml, Catch::Contains("cluster_cycles 500 -&gt; 501 (+1, +0.2 %; tolerance 0 %)"));
    CHECK_THAT(xml, Catch::Contains("<error message=\"the run ended early (fault) &amp; more\""));
    CHECK(xml_escape(std::string("a\x01'b")) == "a&apos;b");
}
