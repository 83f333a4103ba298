// The logger's CSV layout (rocketlogger.md §2), the tidy CSV (columns, units, exact round trip) and
// the exact decimal conversion both rest on.
#include <catch2/catch.hpp>

#include <sstream>

#include <filesystem>
#include <fstream>

#include "sim/trace/decimal.h"
#include "sim/trace/logger_csv_writer.h"
#include "sim/trace/rld_format.h"
#include "sim/trace/synthetic_trace.h"
#include "sim/trace/tidy_csv.h"
#include "sim/trace/tidy_csv_reader.h"

using namespace gap8::trace;

namespace {

std::string temp_path(const std::string& name) {
    auto dir = std::filesystem::path(GAP8SIM_BINARY_DIR) / "tests" / "trace_tmp";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

std::vector<std::string> lines_of(const std::string& path) {
    std::ifstream f(path);
    std::vector<std::string> out;
    for (std::string l; std::getline(f, l);)
        out.push_back(l);
    return out;
}

void write(RowSink& sink, const Trace& t) {
    for (size_t r = 0; r < t.rows(); ++r)
        sink.add_row(t.row(r));
    sink.finish();
}

Trace small_trace() {
    SyntheticSpec spec;
    spec.block_size = 10;
    spec.samples = 25;
    spec.layers = {"conv1"};
    return synthetic_trace(spec);
}

} // namespace

TEST_CASE("decimal text of raw x 10^exponent, exact both ways", "[trace]") {
    CHECK(format_scaled(-593019865, -8) == "-5.93019865");
    CHECK(format_scaled(120000000, -8) == "1.2");
    CHECK(format_scaled(5, -11) == "0.00000000005");
    CHECK(format_scaled(0, -9) == "0");
    CHECK(format_scaled(-7, 0) == "-7");
    CHECK(format_scaled(3, 2) == "300");
    CHECK(format_scaled(INT64_MIN, -3) == "-9223372036854775.808");
    CHECK(parse_scaled("-5.93019865", -8) == -593019865);
    CHECK(parse_scaled("1.2", -8) == 120000000);
    CHECK(parse_scaled("300", 2) == 3);
    CHECK(parse_scaled("0", 2) == 0);
    CHECK(parse_scaled("-9223372036854775.808", -3) == INT64_MIN);
    CHECK_FALSE(parse_scaled("1.234", -2)); // more decimals than the scale holds
    CHECK_FALSE(parse_scaled("12x", 0));
    CHECK_FALSE(parse_scaled("", 0));
    CHECK_FALSE(parse_scaled("9223372036854775808", 0));
    // Why a text does not parse, for the readers' messages.
    CHECK(parse_scaled_value("9223372036854775808", 0).status == ScaledStatus::OutOfRange);
    CHECK(parse_scaled_value("21474836.48", -2).value == 2147483648);
    CHECK(parse_scaled_value("1e400", -8).status == ScaledStatus::NotANumber);
    CHECK(parse_scaled_value(std::string(5000, '9'), -8).status == ScaledStatus::OutOfRange);
    CHECK(parse_scaled_value("1" + std::string(30, '0'), -12).status == ScaledStatus::OutOfRange);
    CHECK(parse_scaled_value("1.234", -2).status == ScaledStatus::TooManyDecimals);
    CHECK(parse_scaled_value("0.0000000000001", -12).status == ScaledStatus::TooManyDecimals);
    CHECK(parse_scaled_value(".", 0).status == ScaledStatus::NotANumber);
    CHECK(parse_scaled_value("-", 0).status == ScaledStatus::NotANumber);
    CHECK(parse_scaled_value("000.500", -1).value == 5);
    CHECK(parse_scaled_value(".5", -1).value == 5);
    CHECK(parse_scaled_value("-0", 0).value == 0);
    for (int64_t v : {INT64_C(0), INT64_C(1), INT64_C(-1), INT64_C(2147483647), INT64_C(-2147483648)})
        for (int e : {-12, -11, -9, -8, -3, 0, 3})
            CHECK(parse_scaled(format_scaled(v, e), e) == v);
}

TEST_CASE("logger CSV: header lines, labels with scales, raw integers", "[trace]") {
    Trace t = small_trace();
    t.info.mac = {0x12, 0x34, 0x56, 0x78, 0x90, 0xab};
    t.info.start_sec = 1494407117;
    t.info.start_nsec = 447893955;
    std::string path = temp_path("logger.csv");
    LoggerCsvWriter w(path, t.info);
    write(w, t);
    auto l = lines_of(path);
    REQUIRE(l.size() == 11 + 25);
    CHECK(l[0] == "RocketLogger CSV File");
    CHECK(l[1] == "File Version,4");
    CHECK(l[2] == "Block Size,10");
    CHECK(l[3] == "Block Count,3                   "); // fixed width 20, rewritten at the end
    CHECK(l[4] == "Sample Count,25                  ");
    CHECK(l[5] == "Sample Rate,1000");
    CHECK(l[6] == "MAC Address,12:34:56:78:90:ab");
    CHECK(l[7] == "Start Time,Wed May 10 09:05:17 2017");
    CHECK(l[8] == "Comment," + t.info.comment);
    CHECK(l[9].empty());
    CHECK(l[10] == ",DI1,DI2,DI3,DI4,DI5,DI6,I1L_valid,I2L_valid,V1 [10nV],V2 [10nV],I1L [10pA],I1H [nA],"
                   "I2L [10pA],I2H [nA]");
    // First row of a block: realtime sec.nsec; other rows: empty first field; values raw.
    CHECK_THAT(l[11], Catch::StartsWith("1494407117.447893955,"));
    CHECK_THAT(l[12], Catch::StartsWith(",0,0,0,0,0,0,1,1,120000000,120000000,"));
    CHECK_THAT(l[21], Catch::StartsWith("1494407117.457929155,")); // + 10 × 1.00352 ms
    std::string expected;
    for (int64_t v : t.row(1))
        expected.append(",").append(std::to_string(v));
    CHECK(l[12] == expected);
}

TEST_CASE("tidy CSV: time_s, channels in SI units with the unit in the name, derived power", "[trace]") {
    Trace t = small_trace();
    std::string path = temp_path("tidy.csv");
    TidyCsvWriter w(path, t.info);
    write(w, t);
    auto l = lines_of(path);
    REQUIRE(l.size() == 26);
    CHECK(l[0] ==
          "time_s,DI1,DI2,DI3,DI4,DI5,DI6,I1L_valid,I2L_valid,V1_V,V2_V,I1L_mA,I1H_mA,I2L_mA,I2H_mA,"
          "fc_vdd_V,fc_current_mA,fc_power_mW,cl_vdd_V,cl_current_mA,cl_power_mW,total_power_mW,layer");
    CHECK_THAT(l[1], Catch::StartsWith("0,0,"));
    {
        // The derived supply voltages repeat V1 and V2 in volts.
        std::vector<std::string> cells;
        std::stringstream row(l[1]);
        for (std::string c; std::getline(row, c, ',');)
            cells.push_back(c);
        REQUIRE(cells.size() >= 19);
        CHECK(std::stod(cells[15]) == Approx(std::stod(cells[9])));
        CHECK(std::stod(cells[18]) == Approx(std::stod(cells[10])));
        CHECK(std::stod(cells[9]) > 0.5); // a real supply voltage, not a zero column
    }
    CHECK_THAT(l[2], Catch::StartsWith("0.00100352,")); // the logger's real sample spacing
    // Inside the layer: DI1 = 1 and the layer column names it; the cluster current is above the
    // low range, so the merged current is I2H.
    std::string mid = l[1 + 12];
    CHECK_THAT(mid, Catch::StartsWith("0.01204224,1,"));
    CHECK_THAT(mid, Catch::EndsWith(",conv1"));
    CHECK_THAT(l[1], Catch::EndsWith(","));
}

TEST_CASE("tidy CSV round trip: raw values bit-exact, markers from the layer column", "[trace]") {
    Trace t = small_trace();
    std::string path = temp_path("tidy_rt.csv");
    TidyCsvWriter w(path, t.info);
    write(w, t);
    TidyCsvReader r(path);
    Trace back = read_all(r);
    REQUIRE(back.info.channels.size() == t.info.channels.size());
    for (size_t k = 0; k < t.info.channels.size(); ++k) {
        CHECK(back.info.channels[k].name == t.info.channels[k].name);
        CHECK(back.info.channels[k].unit == t.info.channels[k].unit);
        CHECK(back.info.channels[k].scale == t.info.channels[k].scale);
        CHECK(back.info.channels[k].link == t.info.channels[k].link);
    }
    CHECK(back.info.sample_rate_Hz == 1000);
    CHECK(back.values == t.values);
    auto m = r.file_markers();
    REQUIRE(m.size() == 1);
    CHECK(m[0].name == "conv1");
    auto expected = markers_of(t);
    CHECK(m[0].first_sample == expected[0].first_sample);
    CHECK(m[0].end_sample == expected[0].end_sample);
}

TEST_CASE("tidy CSV reader: clear errors", "[trace]") {
    std::string path = temp_path("bad_tidy.csv");
    auto write_text = [&](const std::string& text) { std::ofstream(path) << text; };
    write_text("t,V1_V\n0,1\n");
    CHECK_THROWS_WITH(TidyCsvReader(path), Catch::Contains("first line must start with time_s"));
    write_text("time_s,V1_V\n0,1\n0.00100352,1.123456789\n");
    TidyCsvReader r(path);
    std::vector<int64_t> row;
    CHECK(r.next_row(row));
    CHECK_THROWS_WITH(r.next_row(row),
                      Catch::Contains("line 3: column 2 (V1_V): '1.123456789' has more than 8 decimals"));
    write_text("time_s,V1_V\n0,1,2\n");
    TidyCsvReader r2(path);
    CHECK_THROWS_WITH(r2.next_row(row), Catch::Contains("3 fields, the header has 2"));
}
