// The tidy-CSV reader's checks (traces/README.md, "Reading a tidy CSV"): the rate from the time step
// without overflow and only at rates the RocketLogger formats hold, every value in its column's range,
// binary columns 0 or 1, evenly spaced rows; each refusal names the file, the line and the column.
#include <catch2/catch.hpp>

#include <sstream>

#include "sim/trace/tidy_csv_reader.h"

using namespace gap8::trace;

namespace {

std::unique_ptr<TidyCsvReader> reader(const std::string& text) {
    return std::make_unique<TidyCsvReader>(std::make_unique<std::istringstream>(text), "t.csv");
}

/// Reads every row; returns the error message, or "" when the file reads.
std::string error_of(const std::string& text) {
    try {
        auto r = reader(text);
        std::vector<int64_t> row;
        while (r->next_row(row)) {
        }
    } catch (const TraceError& e) {
        return e.what();
    }
    return "";
}

uint32_t rate_of(const std::string& text) { return reader(text)->info().sample_rate_Hz; }

} // namespace

TEST_CASE("tidy CSV rate: the logger's real spacing gives the nominal rate", "[trace]") {
    CHECK(rate_of("time_s,V1_V\n0,1\n0.00100352,1\n") == 1000);
    CHECK(rate_of("time_s,V1_V\n0,1\n1.00352,1\n") == 1);
    CHECK(rate_of("time_s,V1_V\n0,1\n0.334506666666,1\n") == 3); // the writer's floor(1.00352e12 / 3) ps
    CHECK(rate_of("time_s,V1_V\n0,1\n0.00001568,1\n") == 64000);
    // Nominal spacing (1 ms) is 0.35 % off the real one: the rate that spacing really is.
    CHECK(rate_of("time_s,V1_V\n0,1\n0.001,1\n") == 1004);
    // One row: no step, the default.
    CHECK(rate_of("time_s,V1_V\n0,1\n") == 1000);
    // Far from 0: the difference is what counts.
    CHECK(rate_of("time_s,V1_V\n9000000,1\n9000000.00100352,1\n") == 1000);
    CHECK(rate_of("time_s,V1_V\n-9000000,1\n-8999999.99899648,1\n") == 1000);
}

TEST_CASE("tidy CSV rate: far-apart times do not overflow, they are refused as too slow", "[trace]") {
    // t1 - t0 = 1.8e19 ps does not fit int64: it used to wrap and give a rate of garbage.
    CHECK(
        error_of("time_s,V1_V\n-9000000,1\n9000000,1\n") ==
        "t.csv: line 3: time step 18000000 s (5.57511e-08 Sps) is slower than 1 Sps, the slowest rate of the "
        "RocketLogger formats (1 Sps is a step of 1.00352 s)");
    CHECK_THAT(error_of("time_s,V1_V\n-9223372.036854775808,1\n9223372.036854775807,1\n"),
               Catch::Contains("line 3: time step 18446744.073709551615 s"));
}

TEST_CASE("tidy CSV rate: slower than 1 Sps is refused, never read as 0 Sps", "[trace]") {
    // 0.4 Sps used to round to a rate of 0 (and a sample period of 0 s).
    CHECK(error_of("time_s,V1_V\n0,1\n2.5088,1\n") ==
          "t.csv: line 3: time step 2.5088 s (0.4 Sps) is slower than 1 Sps, the slowest rate of the "
          "RocketLogger formats (1 Sps is a step of 1.00352 s)");
    // 0.5 Sps rounds to 1 Sps, whose step is half of it: refused rather than read at the wrong rate.
    CHECK_THAT(error_of("time_s,V1_V\n0,1\n2.00704,1\n"),
               Catch::Contains("line 3: time step 2.00704 s (0.5 Sps) is not the step of a whole number of "
                               "samples per second (the nearest, 1 Sps, has a step of 1.00352 s)"));
    CHECK_THAT(error_of("time_s,V1_V\n0,1\n0.000001,1\n"), Catch::Contains("is faster than 64000 Sps"));
    CHECK_THAT(error_of("time_s,V1_V\n0,1\n0,1\n"),
               Catch::Contains("line 3: column 1 (time_s): 0 s is not after"));
    CHECK_THAT(error_of("time_s,V1_V\n1,1\n0,1\n"), Catch::Contains("time_s must increase"));
}

TEST_CASE("tidy CSV time: out of range, not a number, unevenly spaced", "[trace]") {
    CHECK(error_of("time_s,V1_V\n0,1\n10000000,1\n") ==
          "t.csv: line 3: column 1 (time_s): '10000000' is out of range: time_s is at most "
          "9223372.036854775807 s in magnitude (64-bit picoseconds, about 106 days)");
    CHECK_THAT(error_of("time_s,V1_V\n1e3,1\n"),
               Catch::Contains("line 2: column 1 (time_s): '1e3' is not a number"));
    CHECK_THAT(error_of("time_s,V1_V\n0.0000000000001,1\n"), Catch::Contains("has more than 12 decimals"));
    CHECK_THAT(
        error_of("time_s,V1_V\n0,1\n0.00100352,1\n0.00300,1\n"),
        Catch::Contains("line 4: column 1 (time_s): 0.003 s is not the time of sample 2 (0.00200704 s"));
    CHECK(error_of("time_s,V1_V\n0,1\n0.001,1\n0.002,1\n0.003,1\n") == ""); // rounded decimals are fine
}

TEST_CASE("tidy CSV values: a too-large value is out of range, with the column and the limit", "[trace]") {
    // It used to say "not a number with at most 8 decimals".
    CHECK(error_of("time_s,V1_V\n0,1\n0.00100352,21.5\n") ==
          "t.csv: line 3: column 2 (V1_V): '21.5' is out of range: the column holds -21.47483648 to "
          "21.47483647 (32-bit values in steps of 1e-8, as the logger stores them)");
    CHECK_THAT(error_of("time_s,I1L_mA\n0,99999999999999999999999\n"),
               Catch::Contains("line 2: column 2 (I1L_mA): '99999999999999999999999' is out of range: the "
                               "column holds -21.47483648 to 21.47483647"));
    CHECK(error_of("time_s,V1_V\n0,21.47483647\n") == "");
    CHECK(error_of("time_s,V1_V\n0,-21.47483648\n") == "");
    CHECK_THAT(error_of("time_s,V1_V\n0,1.123456789\n"),
               Catch::Contains("line 2: column 2 (V1_V): '1.123456789' has more than 8 decimals"));
    CHECK_THAT(error_of("time_s,V1_V\n0,abc\n"), Catch::Contains("column 2 (V1_V): 'abc' is not a number"));
    CHECK_THAT(error_of("time_s,V1_V\n0,\x01\xff\n"), Catch::Contains("'\\x01\\xff' is not a number"));
}

TEST_CASE("tidy CSV binary columns: only 0 and 1", "[trace]") {
    // 2 and 5 used to be read and converted to 1 without a word.
    CHECK(error_of("time_s,DI1,V1_V\n0,0,1\n0.00100352,2,1\n") ==
          "t.csv: line 3: column 2 (DI1): '2' is not 0 or 1 (a binary channel)");
    CHECK_THAT(error_of("time_s,DI1,I1L_valid,I1L_mA\n0,1,5,0\n"),
               Catch::Contains("line 2: column 3 (I1L_valid): '5' is not 0 or 1"));
    CHECK_THAT(error_of("time_s,DI1,V1_V\n0,-1,1\n"), Catch::Contains("'-1' is not 0 or 1"));
    CHECK_THAT(error_of("time_s,DI1,V1_V\n0,1.0,1\n"), Catch::Contains("'1.0' is not 0 or 1"));
    auto r = reader("time_s,DI1,V1_V\n0,1,1\n0.00100352,0,1\n");
    std::vector<int64_t> row;
    REQUIRE(r->next_row(row));
    CHECK(row[0] == 1);
    REQUIRE(r->next_row(row));
    CHECK(row[0] == 0);
}

TEST_CASE("tidy CSV header: empty and duplicate columns are refused", "[trace]") {
    CHECK_THAT(error_of("time_s,V1_V,V1_V\n0,1,1\n"),
               Catch::Contains("line 1: column 3 ('V1_V'): duplicate"));
    CHECK_THAT(error_of("time_s,V1_V,V1\n0,1,1\n"), Catch::Contains("a second column for channel V1"));
    CHECK_THAT(error_of("time_s,,V1_V\n0,1,1\n"), Catch::Contains("line 1: column 2: empty column name"));
}
