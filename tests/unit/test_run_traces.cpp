// The run's trace files: PowerSeries -> Trace (currents from energies, ranges, DI1/DI2, comment), the five
// files written whole, the energy read back from power.rld, power.rld == power_tidy.csv, clear errors.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "sim/trace/power_channels.h"
#include "sim/trace/rld_format.h"
#include "sim/trace/trace_file.h"
#include "sim/trace/trace_stats.h"
#include "sim/tracing/run_traces.h"
#include "tests/support/power_series_fixture.h"

using namespace gap8::trace;
namespace fs = std::filesystem;

namespace {

std::string out_dir(const std::string& name) {
    fs::path dir = fs::path(GAP8SIM_BINARY_DIR) / "tests" / "run_traces" / name;
    fs::remove_all(dir);
    return dir.string();
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Two windows per domain with known currents: 1 mA (low range) and 5 mA (high range, low saturated).
PowerSeries two_window_series() {
    PowerSeries s;
    s.sample_rate_Hz = 1000;
    s.fc_vdd_V = 1.0, s.cl_vdd_V = 1.2, s.fc_mhz = 50, s.cl_mhz = 100;
    TraceInfo info;
    info.sample_rate_Hz = 1000;
    double dt = info.sample_period_s(); // 1.00352 ms: the logger's real spacing, not 1 ms
    s.fc_J = {1e-3 * 1.0 * dt, 5e-3 * 1.0 * dt};
    s.cl_J = {5e-3 * 1.2 * dt, 1e-3 * 1.2 * dt};
    s.di1 = {1, 0};
    s.di2 = {1, 1};
    s.layers = {{"conv", 0, 1}, {"fc", 1, 2}};
    s.layer_names = {"conv", "fc"};
    s.label = "unit \u03b31.0";
    return s;
}

int64_t at(const Trace& t, size_t row, const char* channel) { return t.row(row)[t.info.find(channel)]; }

} // namespace

TEST_CASE("run block size: the logger's fastest update rate (10 Hz) that divides the rate", "[trace]") {
    CHECK(run_block_size(64000, 100000) == 6400);
    CHECK(run_block_size(1000, 100000) == 100);
    CHECK(run_block_size(25, 100000) == 5);   // 5 Hz update
    CHECK(run_block_size(2, 100000) == 1);    // 2 Hz
    CHECK(run_block_size(1, 100000) == 1);    // 1 Hz
    CHECK(run_block_size(7, 100000) == 7);    // only 1 Hz divides
    CHECK(run_block_size(64000, 675) == 675); // shorter than a block: one block, no padding
    CHECK(run_block_size(64000, 6400) == 6400);
}

TEST_CASE("power series -> trace: I = E / (V x spacing), low and high ranges, DI1/DI2, header", "[trace]") {
    PowerSeries s = two_window_series();
    Trace t = power_series_trace(s);
    REQUIRE(t.rows() == 2);
    CHECK(t.info.channels.size() == sim_channels(4).size());
    for (size_t k = 0; k < t.info.channels.size(); ++k)
        CHECK(t.info.channels[k].name == sim_channels(4)[k].name);
    CHECK(at(t, 0, "V1") == 100000000); // 1.0 V in 10 nV
    CHECK(at(t, 0, "V2") == 120000000);
    // FC: 1 mA in the low range (10 pA steps), valid; then 5 mA: low saturated at 2 mA and invalid.
    CHECK(at(t, 0, "I1L") == 100000000);
    CHECK(at(t, 0, "I1H") == 1000000);
    CHECK(at(t, 0, "I1L_valid") == 1);
    CHECK(at(t, 1, "I1L") == 200000000);
    CHECK(at(t, 1, "I1H") == 5000000);
    CHECK(at(t, 1, "I1L_valid") == 0);
    CHECK(at(t, 0, "I2H") == 5000000);
    CHECK(at(t, 0, "I2L_valid") == 0);
    CHECK(at(t, 1, "I2L") == 100000000);
    CHECK(at(t, 1, "I2L_valid") == 1);
    CHECK(at(t, 0, "DI1") == 1);
    CHECK(at(t, 1, "DI1") == 0);
    CHECK(at(t, 1, "DI2") == 1);
    for (const char* di : {"DI3", "DI4", "DI5", "DI6"})
        CHECK((at(t, 0, di) == 0 && at(t, 1, di) == 0));
    CHECK(t.info.comment == "gap8sim run; unit gamma1.0; FC 50 MHz 1.00 V, cluster 100 MHz 1.20 V; "
                            "run_samples=2; layers=conv,fc;markers=toggle");
    CHECK(run_samples(t.info.comment) == 2);
    CHECK(run_samples("gap8sim synthetic trace; layers=a") == 0);
    CHECK(marker_names(t.info.comment) == std::vector<std::string>{"conv", "fc"});
    REQUIRE(t.markers.size() == 2);
    CHECK((t.markers[1].name == "fc" && t.markers[1].first_sample == 1 && t.markers[1].end_sample == 2));
    CHECK(t.info.file_version == 4);
    CHECK(t.info.sample_rate_Hz == 1000);
    CHECK(t.info.block_size == 2); // 2 samples: one block of 2
    CHECK(t.info.start_sec == 1767225600);
    CHECK(t.info.mac == std::array<uint8_t, 6>{0x02, 0x00, 0x00, 0x00, 0x8a, 0x08});
}

TEST_CASE("comment text: printable ASCII, separators that would break the fields replaced", "[trace]") {
    CHECK(comment_text("resblock \u03b30.125") == "resblock gamma0.125");
    CHECK(comment_text("a;b,c\t\u00e9x") == "a_b,c_?x");
    CHECK(comment_text("B1.conv1,x", true) == "B1.conv1_x");
    PowerSeries s = two_window_series();
    s.layer_names = {"a,b", "c;d"};
    Trace t = power_series_trace(s);
    CHECK(marker_names(t.info.comment) == std::vector<std::string>{"a_b", "c_d"});
}

TEST_CASE("power series -> trace: bad series are clear errors", "[trace]") {
    PowerSeries empty;
    CHECK_THROWS_WITH(power_series_trace(empty), "power series: no samples");
    PowerSeries s = two_window_series();
    s.cl_J.pop_back();
    CHECK_THROWS_WITH(power_series_trace(s), "power series: 2 FC windows but 1 cluster windows");
    s = two_window_series();
    s.di1.push_back(0);
    CHECK_THROWS_WITH(power_series_trace(s), "power series: 3 levels of DI1 for 2 windows");
    s = two_window_series();
    s.cl_J[1] = std::nan("");
    CHECK_THROWS_WITH(power_series_trace(s),
                      Catch::StartsWith("power series: window 1: cluster energy nan J"));
    s = two_window_series();
    s.fc_J[0] = 3.0 * 1.0 * 1.00352e-3; // 3 A: beyond the high range's int32 of nA
    CHECK_THROWS_WITH(power_series_trace(s), Catch::Contains("window 0: FC energy") &&
                                                 Catch::Contains("beyond the logger's high range"));
    s = two_window_series();
    s.layers[1].end_sample = 3;
    CHECK_THROWS_WITH(power_series_trace(s), "power series: layer 'fc' spans samples 1..3 of 2");
    s = two_window_series();
    s.cl_vdd_V = 0;
    CHECK_THROWS_WITH(power_series_trace(s), Catch::StartsWith("power series: cluster supply 0 V"));
}

TEST_CASE("padding to full blocks: zero current, supplies and DI levels held", "[trace]") {
    Trace t = power_series_trace(two_window_series()); // one block of its 2 samples
    CHECK(t.info.block_size == 2);
    t.info.block_size = 100; // as a run longer than a block of 1 kSps would have
    pad_to_full_blocks(t);
    REQUIRE(t.rows() == 100);
    CHECK(at(t, 99, "V2") == 120000000);
    CHECK(at(t, 99, "DI2") == 1);
    CHECK(at(t, 99, "DI1") == 0);
    for (const char* ch : {"I1L", "I1H", "I2L", "I2H"})
        CHECK(at(t, 50, ch) == 0);
    CHECK(at(t, 50, "I1L_valid") == 1);
    pad_to_full_blocks(t); // whole already: unchanged
    CHECK(t.rows() == 100);
}

TEST_CASE("run trace files: the five files, whole, deterministic", "[trace]") {
    PowerSeries s = gap8::test::nine_layer_series(64000, 10000); // longer than a block: the last one padded
    std::string dir = out_dir("nine_layers") + "/sub";           // created with its parent
    const std::string report = "{\"layers\": 9}\n";
    write_run_traces(dir, s, report, "Tiny-PULP-Dronet \u03b3 0.125, no by-pass");
    for (const char* f : {"power.rld", "power.csv", "power_tidy.csv", "power.svg", "report.json"}) {
        INFO(f);
        CHECK(fs::file_size(dir + "/" + f) > 0);
    }
    for (const auto& e : fs::directory_iterator(dir))
        CHECK(e.path().extension() != ".partial");
    CHECK(slurp(dir + "/report.json") == report);

    Trace rld = load_trace(dir + "/power.rld");
    size_t rows = (s.samples() + 6399) / 6400 * 6400; // full blocks of 6400 (10 Hz update at 64 kSps)
    CHECK(rld.rows() == rows);
    CHECK(rld.info.block_size == 6400);
    CHECK(rld.info.comment.starts_with("gap8sim run; resblock gamma0.125 no by-pass; FC 50 MHz 1.00 V"));

    std::string csv = slurp(dir + "/power.csv");
    CHECK(csv.starts_with("RocketLogger CSV File\nFile Version,4\nBlock Size,6400\n"));
    CHECK_THAT(csv, Catch::Contains(fmt::format("Sample Count,{:<20}\n", rows)));
    CHECK(std::count(csv.begin(), csv.end(), '\n') == (long)(rows + 11)); // 10 header lines, labels, rows

    std::string svg = slurp(dir + "/power.svg");
    CHECK(svg.starts_with("<?xml"));
    CHECK(svg.ends_with("</svg>\n"));
    CHECK_THAT(svg, Catch::Contains("Tiny-PULP-Dronet \u03b3 0.125, no by-pass"));
    CHECK_THAT(svg, Catch::Contains("FC 50 MHz 1.00 V, cluster 100 MHz 1.00 V, 64 kSps"));

    std::string again = out_dir("nine_layers_again");
    write_run_traces(again, s, report, "Tiny-PULP-Dronet \u03b3 0.125, no by-pass");
    for (const char* f : {"power.rld", "power.csv", "power_tidy.csv", "power.svg"}) {
        INFO(f);
        CHECK(slurp(dir + "/" + f) == slurp(again + "/" + f));
    }
}

TEST_CASE("run trace files: energy read back from power.rld = the series' energy within quantisation",
          "[trace]") {
    PowerSeries s = gap8::test::nine_layer_series();
    std::string dir = out_dir("energy");
    write_run_traces(dir, s, "{}", "");
    double fc_J = 0, cl_J = 0;
    for (size_t k = 0; k < s.samples(); ++k)
        fc_J += s.fc_J[k], cl_J += s.cl_J[k];

    std::unique_ptr<RowSource> source = open_trace(dir + "/power.rld");
    TraceStats stats = compute_stats(*source);
    REQUIRE(stats.energy_names == std::vector<std::string>{"fc", "cl", "total"});

    // The bound: each sample's current is rounded to half a step of the range it is read from (5 pA
    // low, 0.5 nA high), so its energy is off by at most V x half a step x spacing; padding adds 0 A.
    // Summing in double adds at most ~1e-12 relative.
    Trace t = load_trace(dir + "/power.rld");
    double dt = t.info.sample_period_s(), fc_bound = 0, cl_bound = 0;
    size_t fc_high = 0, cl_high = 0;
    for (size_t r = 0; r < t.rows(); ++r) {
        bool fc_low = at(t, r, "I1L_valid"), cl_low = at(t, r, "I2L_valid");
        fc_bound += s.fc_vdd_V * (fc_low ? 5e-12 : 5e-10) * dt;
        cl_bound += s.cl_vdd_V * (cl_low ? 5e-12 : 5e-10) * dt;
        fc_high += !fc_low, cl_high += !cl_low;
    }
    REQUIRE(fc_high > 0); // both ranges exercised
    REQUIRE(fc_high < s.samples());
    REQUIRE(cl_high > 0);
    CHECK(std::fabs(stats.energy_J[0] - fc_J) <= fc_bound + 1e-12 * fc_J);
    CHECK(std::fabs(stats.energy_J[1] - cl_J) <= cl_bound + 1e-12 * cl_J);
    CHECK(std::fabs(stats.energy_J[2] - (fc_J + cl_J)) <= fc_bound + cl_bound + 1e-12 * (fc_J + cl_J));
    // The bound is tight enough to catch a wrong spacing (1/rate instead of 1.00352/rate: 0.35 %).
    CHECK(fc_bound < 1e-4 * fc_J);
    CHECK(cl_bound < 1e-4 * cl_J);
}

TEST_CASE("run trace files: power.rld read back equals power_tidy.csv read back", "[trace]") {
    for (uint32_t rate : {64000u, 1000u}) { // 1 kSps too, not only the default rate
        INFO(rate);
        PowerSeries s =
            rate == 64000 ? gap8::test::nine_layer_series() : gap8::test::nine_layer_series(1000, 700);
        std::string dir = out_dir("rld_tidy_" + std::to_string(rate));
        write_run_traces(dir, s, "{}", "");
        Trace rld = load_trace(dir + "/power.rld"), tidy = load_trace(dir + "/power_tidy.csv");
        CHECK(tidy.info.sample_rate_Hz == rld.info.sample_rate_Hz);
        REQUIRE(tidy.info.channels.size() == rld.info.channels.size());
        for (size_t k = 0; k < rld.info.channels.size(); ++k) {
            CHECK(tidy.info.channels[k].name == rld.info.channels[k].name);
            CHECK(tidy.info.channels[k].unit == rld.info.channels[k].unit);
            CHECK(tidy.info.channels[k].scale == rld.info.channels[k].scale);
        }
        REQUIRE(tidy.rows() == rld.rows());
        CHECK(tidy.values == rld.values);
        // And both are the series' trace, padded.
        Trace expected = power_series_trace(s);
        pad_to_full_blocks(expected);
        CHECK(rld.values == expected.values);
    }
}

TEST_CASE("run trace files: an unwritable directory or file is a clear error", "[trace]") {
    PowerSeries s = gap8::test::nine_layer_series(1000, 500);
    std::string dir = out_dir("unwritable");
    fs::create_directories(dir);
    std::ofstream(dir + "/plain") << "x";
    CHECK_THROWS_WITH(write_run_traces(dir + "/plain/traces", s, "{}", ""),
                      dir + "/plain/traces: cannot create the trace directory: Not a directory");
    CHECK_THROWS_WITH(write_run_traces(dir + "/plain", s, "{}", ""),
                      dir + "/plain: cannot create the trace directory: Not a directory");

    // power.svg cannot replace a directory of that name: the error names it and the reason, and the
    // files written before it are removed again (no half set), with no temporary left.
    std::string d2 = dir + "/set";
    fs::create_directories(d2 + "/power.svg/x");
    CHECK_THROWS_WITH(write_run_traces(d2, s, "{}", ""), d2 + "/power.svg: cannot write it: Is a directory");
    for (const auto& e : fs::directory_iterator(d2))
        CHECK(e.path().filename() == "power.svg");
}
