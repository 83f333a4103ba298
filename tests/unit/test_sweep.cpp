// gap8sim sweep's library (sim/sweep/): the sweep file, the points' order and count, sharding, the rows,
// merge and its refusals, the Pareto front and the plot. The runs themselves: tests/cli/sweep.sh.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "sim/config/config.h"
#include "sim/sweep/merge.h"
#include "sim/sweep/pareto.h"
#include "sim/sweep/point_config.h"
#include "sim/sweep/points.h"
#include "sim/sweep/results.h"
#include "sim/sweep/shard.h"
#include "sim/sweep/sweep_file.h"
#include "sim/sweep/sweep_plot.h"

using namespace gap8;
namespace fs = std::filesystem;

namespace {

/// A folder of its own under the build tree (CTest runs the cases in parallel).
struct TempDir {
    fs::path dir;
    explicit TempDir(const std::string& name)
        : dir(fs::path(GAP8SIM_BINARY_DIR) / "tests" / "sweep_tmp" / name) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~TempDir() { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }
};

std::string sweep_error(const TempDir& t, const std::string& text) {
    const std::string path = t.write("s.yaml", text);
    try {
        sweep::expand(sweep::read_sweep_file(path));
    } catch (const config::ConfigError& e) {
        return e.what();
    }
    return "";
}

std::string scalar(const sweep::Point& p, const std::string& name) {
    for (const auto& [n, v] : p.params)
        if (n == name) return v.IsDefined() && !v.IsNull() ? v.Scalar() : "-";
    return "?";
}

} // namespace

TEST_CASE("sweep file: fixed keys, short forms and axes become run files, the product's order", "[sweep]") {
    const TempDir t("axes");
    const std::string path = t.write("s.yaml", "network: resblock\n"
                                               "opp: max-performance\n"
                                               "axes:\n"
                                               "  gamma: [0.125, 0.25, 0.5, 1.0]\n"
                                               "  bypass: [true, false]\n"
                                               "  cores: [4, 8]\n");
    const sweep::SweepFile s = sweep::read_sweep_file(path);
    REQUIRE(s.param_names == std::vector<std::string>{"network.gamma", "network.bypass", "cores"});
    CHECK(sweep::point_count(s) == 16);
    const std::vector<sweep::Point> points = sweep::expand(s);
    REQUIRE(points.size() == 16);
    // The last axis is the fastest: nested loops in file order.
    CHECK(sweep::params_text(points[0]) == "network.gamma=0.125 network.bypass=true cores=4");
    CHECK(sweep::params_text(points[1]) == "network.gamma=0.125 network.bypass=true cores=8");
    CHECK(sweep::params_text(points[2]) == "network.gamma=0.125 network.bypass=false cores=4");
    CHECK(sweep::params_text(points[15]) == "network.gamma=1.0 network.bypass=false cores=8");
    for (size_t i = 0; i < points.size(); ++i)
        CHECK(points[i].index == static_cast<int>(i));
    // Each point reads as the run file it stands for.
    const session::RunChoices& c = points[7].choices; // gamma 0.25, bypass false, cores 8
    CHECK(c.network == "resblock");
    CHECK(c.gamma == 0.25);
    CHECK(c.bypass == false);
    CHECK(c.opp == "max-performance");
    REQUIRE(c.platform.size() == 1);
    CHECK(c.platform[0].path == "cluster.cores");
    CHECK(c.platform[0].value == "8");
    // Every point is a different configuration, and the same file gives the same hashes.
    std::set<std::string> hashes;
    for (const sweep::Point& p : points)
        hashes.insert(sweep::resolve_point(p, path).hash);
    CHECK(hashes.size() == 16);
    CHECK(sweep::resolve_point(sweep::expand(sweep::read_sweep_file(path))[7], path).hash ==
          sweep::resolve_point(points[7], path).hash);
}

TEST_CASE("sweep file: the run file's own spelling, a points list, platform and power keys", "[sweep]") {
    const TempDir t("spelling");
    const std::string path =
        t.write("s.yaml", "network: {block: resblock, gamma: 0.125}\n"
                          "points:\n"
                          "  - {network.bypass: true, platform.cluster.tcdm.banks: 8}\n"
                          "  - {network.bypass: false, power.calibration.dynamic_scale: 1.1}\n"
                          "  - {fc_mhz: 100, l2_budget_bytes: 300000}\n");
    const sweep::SweepFile s = sweep::read_sweep_file(path);
    CHECK(s.param_names == std::vector<std::string>{"network.bypass", "platform.cluster.tcdm.banks",
                                                    "power.calibration.dynamic_scale", "clocks.fc_mhz",
                                                    "l2_budget_bytes"});
    const std::vector<sweep::Point> points = sweep::expand(s);
    REQUIRE(points.size() == 3);
    CHECK(points[0].choices.bypass == true);
    CHECK(points[0].choices.gamma == 0.125);
    CHECK(scalar(points[0], "power.calibration.dynamic_scale") == "-"); // not set by that point
    CHECK(sweep::resolve_point(points[0], path).platform.get_uint("cluster.tcdm.banks") == 8);
    CHECK(sweep::resolve_point(points[1], path).power.get_double("power.calibration.dynamic_scale") == 1.1);
    CHECK(sweep::resolve_point(points[2], path).platform.get_double("clocks.fc_mhz") == 100);
    CHECK(sweep::resolve_point(points[2], path).op_point.rfind("100/", 0) == 0);
    CHECK(points[2].choices.l2_budget_bytes == 300000);
    CHECK_THAT(sweep::resolve_point(points[2], path).run_file, Catch::Contains("l2_budget_bytes: 300000"));
    // The run file the point runs as reads back to the same choices.
    const std::string run = t.write("p.yaml", sweep::resolve_point(points[1], path).run_file);
    const session::RunChoices back = session::read_run_file(run);
    CHECK(back.bypass == false);
    CHECK(back.gamma == 0.125);
    REQUIRE(back.power.size() == 1);
    CHECK(back.power[0].path == "power.calibration.dynamic_scale");
}

TEST_CASE("sweep file: errors name the file, the line and the YAML path", "[sweep]") {
    const TempDir t("errors");
    CHECK_THAT(sweep_error(t, "axes:\n  gama: [0.125]\n"),
               Catch::Contains("s.yaml:2: axes.gama: unknown key (did you mean gamma?)"));
    CHECK_THAT(sweep_error(t, "netwrk: resblock\n"),
               Catch::Contains("s.yaml:1: netwrk: unknown key (did you mean network?)"));
    CHECK_THAT(sweep_error(t, "network: resblock\naxes:\n  gamma: [0.125,\n   0.3]\n"),
               Catch::Contains("s.yaml:4: network.gamma: gamma 0.3 is not one of"));
    CHECK_THAT(sweep_error(t, "cores: 4\naxes:\n  cores: [2, 8]\n"),
               Catch::Contains("s.yaml:3: axes.cores: cores is also a fixed key (line 1)"));
    CHECK_THAT(sweep_error(t, "axes:\n  gamma: [0.125]\n  network.gamma: [0.5]\n"),
               Catch::Contains("s.yaml:3: axes.network.gamma: a second axis of network.gamma"));
    CHECK_THAT(sweep_error(t, "axes:\n  cores: [2, 2]\n"),
               Catch::Contains("s.yaml:2: axes.cores[1]: 2 twice"));
    CHECK_THAT(sweep_error(t, "axes:\n  cores: 2\n"),
               Catch::Contains("s.yaml:2: axes.cores: expected a non-empty list"));
    CHECK_THAT(sweep_error(t, "points:\n  - {cores: 2}\n  - 3\n"),
               Catch::Contains("s.yaml:3: points[1]: expected a map"));
    CHECK_THAT(sweep_error(t, "trace: {dir: x}\n"),
               Catch::Contains("s.yaml:1: trace: a sweep writes no power traces"));
    CHECK_THAT(sweep_error(t, "axes:\n  platform.cluster.tcdm.bankz: [8]\n"),
               Catch::Equals("")); // resolved later
    const std::string path = t.write("p.yaml", "axes:\n  platform.cluster.tcdm.bankz: [8]\n");
    const auto points = sweep::expand(sweep::read_sweep_file(path));
    CHECK_THROWS_WITH(sweep::resolve_point(points[0], path),
                      Catch::Contains("p.yaml:2: platform.cluster.tcdm.bankz: unknown key"));
}

TEST_CASE("sweep shards: disjoint, covering, stable, I/N checked", "[sweep]") {
    for (int n : {1, 2, 3, 4, 7}) {
        std::vector<int> owner(50, 0);
        for (int i = 1; i <= n; ++i) {
            const sweep::Shard s = sweep::parse_shard(fmt::format("{}/{}", i, n));
            for (int p = 0; p < 50; ++p)
                if (s.contains(p)) owner[static_cast<size_t>(p)] += i * 100 + 1; // one owner each: count 1
        }
        for (int p = 0; p < 50; ++p) {
            CHECK(owner[static_cast<size_t>(p)] % 100 == 1);         // exactly one shard
            CHECK(owner[static_cast<size_t>(p)] / 100 == p % n + 1); // the same one every time
        }
    }
    for (const char* bad : {"0/4", "5/4", "1/0", "1", "a/b", "1/4x", "/4", "2/", "-1/4"})
        CHECK_THROWS_AS(sweep::parse_shard(bad), std::invalid_argument);
    CHECK(sweep::parse_shard("3/4").text() == "3/4");
}

TEST_CASE("sweep rows: a run's report, a failed run, a killed one", "[sweep]") {
    const TempDir t("rows");
    const std::string path = t.write("s.yaml", "network: resblock\naxes:\n  gamma: [0.125]\n");
    const auto points = sweep::expand(sweep::read_sweep_file(path));
    const sweep::ResolvedPoint r = sweep::resolve_point(points[0], path);
    const sweep::PlanSummary plan{.totals = {{"l2_peak_dory_prefetch_bytes", 120164}}, .error = {}};
    const std::string report = R"({"gap8sim": {"version": "0.1.0", "commit": "abc1234"},
        "network": {"id": "resblock-g0.125-bypass"}, "fc_mhz": 250.0, "cores": 8,
        "frames": [{"cluster_cycles": 100, "fc_cycles": 150}, {"cluster_cycles": 200, "fc_cycles": 250}],
        "average": {"time_ms": 2.0, "fps": 500.0, "power": {"energy_J": 2e-4, "power_mW": 100.0}},
        "check": {"result": "passed"}})";
    const sweep::Row ok = sweep::make_row(
        points[0], r, plan, {.exit_status = 0, .signal = 0, .out = report, .err = ""}, "0.1.0", "zzz");
    CHECK(ok["status"] == "ok");
    CHECK(ok["cluster_cycles"] == 150);
    CHECK(ok["fc_cycles"] == 200);
    CHECK(ok["energy_uJ"].get<double>() == Approx(200));
    CHECK(ok["l2_peak_bytes"] == 120164);
    CHECK(ok["gap8sim_commit"] == "abc1234"); // the run's own
    CHECK(ok["params"]["network.gamma"] == 0.125);
    CHECK(ok["error"].is_null());
    const sweep::Row failed = sweep::make_row(
        points[0], r, plan, {.exit_status = 2, .signal = 0, .out = "", .err = "gap8sim: bad thing\n"},
        "0.1.0", "zzz");
    CHECK(failed["status"] == "failed");
    CHECK(failed["error"] == "exit status 2: gap8sim: bad thing");
    CHECK(failed["fps"].is_null());
    CHECK(failed["gap8sim_commit"] == "zzz");
    const sweep::Row killed = sweep::make_row(
        points[0], r, plan, {.exit_status = -1, .signal = 11, .out = "", .err = ""}, "0.1.0", "zzz");
    CHECK_THAT(killed["error"].get<std::string>(), Catch::StartsWith("killed by signal 11"));
    // The CSV line has as many fields as the header, and quotes what needs it.
    const std::vector<std::string> params = {"network.gamma"};
    const std::string header = sweep::csv_header(params);
    CHECK(header.rfind("point,status,config_hash,param.network.gamma,network,", 0) == 0);
    const sweep::Row comma = sweep::make_row(
        points[0], r, plan, {.exit_status = 1, .signal = 0, .out = "", .err = "a, \"b\""}, "0.1.0", "zzz");
    CHECK_THAT(sweep::csv_line(comma, params), Catch::EndsWith(",\"exit status 1: a, \"\"b\"\"\"\n"));
}

namespace {

/// A results folder as a shard of a sweep writes it.
void fake_results(const std::string& dir, const std::string& hash, const std::string& commit,
                  const std::vector<int>& points) {
    fs::create_directories(dir);
    sweep::write_manifest(dir, sweep::manifest_json("s.yaml", hash, 4, {"cores"}, "1/2", "0.1.0", commit));
    std::vector<sweep::Row> rows;
    for (int p : points)
        rows.push_back(sweep::Row{{"point", p},
                                  {"status", "ok"},
                                  {"config_hash", fmt::format("h{}", p)},
                                  {"params", {{"cores", p}}},
                                  {"fps", 10.0 * p}});
    sweep::write_results(dir, rows, {"cores"});
}

} // namespace

TEST_CASE("sweep merge: joins shards in point order, refuses two sweeps or two commits", "[sweep]") {
    const TempDir t("merge");
    const std::string a = (t.dir / "a").string(), b = (t.dir / "b").string(), out = (t.dir / "out").string();
    fake_results(a, "s1", "c1", {2, 0});
    fake_results(b, "s1", "c1", {1});
    const sweep::MergeSummary m = sweep::merge_sweeps({a, b}, out);
    CHECK(m.rows == 3);
    CHECK(m.missing == std::vector<int>{3});
    const std::vector<sweep::Row> rows = sweep::read_rows(out + "/results.jsonl");
    REQUIRE(rows.size() == 3);
    for (int i = 0; i < 3; ++i)
        CHECK(rows[static_cast<size_t>(i)]["point"] == i);
    CHECK(sweep::read_manifest(out)->at("shard").is_null());
    const std::string other = (t.dir / "other").string(), commit = (t.dir / "commit").string();
    fake_results(other, "s2", "c1", {3});
    fake_results(commit, "s1", "c2", {3});
    const std::string out2 = (t.dir / "out2").string();
    CHECK_THROWS_WITH(sweep::merge_sweeps({a, other}, out2), Catch::Contains("hold different sweeps"));
    CHECK_THROWS_WITH(sweep::merge_sweeps({a, commit}, out2), Catch::Contains("different gap8sim builds"));
    CHECK_THROWS_WITH(sweep::merge_sweeps({a, (t.dir / "none").string()}, out2),
                      Catch::Contains("no sweep.json"));
    CHECK_FALSE(fs::exists(out2));
}

TEST_CASE("sweep Pareto front: dominated points off it, ties on it", "[sweep]") {
    // (energy, fps): less energy and more fps are better.
    const std::vector<sweep::Objective2> pts = {{1, 10}, {2, 20}, {2, 15}, {3, 20}, {0.5, 5}, {1, 10}};
    CHECK(sweep::pareto_front(pts, false, true) == std::vector<bool>{true, true, false, false, true, true});
    // Both smaller is better.
    CHECK(sweep::pareto_front({{1, 3}, {2, 2}, {3, 1}, {3, 3}}, false, false) ==
          std::vector<bool>{true, true, true, false});
}

TEST_CASE("sweep plot: the front marked, every point numbered, colours per gamma", "[sweep]") {
    std::vector<sweep::Row> rows;
    const double energy[] = {100, 200, 150, 300}, fps[] = {50, 90, 40, 95}, lat[] = {20, 11, 25, 10.5},
                 l2[] = {80e3, 120e3, 90e3, 200e3};
    for (int i = 0; i < 4; ++i)
        rows.push_back(sweep::Row{{"point", i},
                                  {"status", "ok"},
                                  {"network", i < 2 ? "resblock-g0.125-bypass" : "resblock-g1.0-bypass"},
                                  {"opp", i % 2 ? "max-performance" : "energy-efficient"},
                                  {"fps", fps[i]},
                                  {"energy_uJ", energy[i]},
                                  {"latency_ms", lat[i]},
                                  {"l2_peak_bytes", l2[i]},
                                  {"params", {{"cores", i}}}});
    rows.push_back(sweep::Row{{"point", 4}, {"status", "failed"}});
    const std::vector<sweep::PlotPoint> pts = sweep::plot_points(rows);
    REQUIRE(pts.size() == 4);
    CHECK(pts[0].colour_key == "γ 0.125");
    CHECK(pts[3].colour_key == "γ 1.0");
    CHECK(pts[1].shape_key == "max-performance");
    const std::string svg = sweep::sweep_plot_svg(pts, "t");
    // fps/energy front: 0, 1 and 3 (2 is beaten by 0); latency/L2 front: 0, 1 and 3 (2 by 0).
    auto count = [&](const std::string& what) {
        size_t n = 0;
        for (size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1))
            ++n;
        return n;
    };
    CHECK(count("class=\"front\"") == 6);
    CHECK(count("class=\"dominated\"") == 2);
    CHECK(count("class=\"front-line\"") == 2);
    CHECK(svg.find("γ 0.125") != std::string::npos);
    CHECK(svg.find("3: cores=3") != std::string::npos);
    CHECK(svg.rfind("</svg>") != std::string::npos);
}
