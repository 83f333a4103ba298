// The logger's CSV read back: what gap8sim writes (power.csv, convert --to logger-csv) round-trips raw value
// for raw value; a file as the RocketLogger writes it in CSV mode (1.x channel order, header as the device
// pads it) reads; what breaks the layout is an error naming the line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include "sim/trace/logger_csv_reader.h"
#include "sim/trace/logger_csv_writer.h"
#include "sim/trace/synthetic_trace.h"
#include "sim/trace/trace_file.h"
#include "sim/trace/trace_stats.h"

using namespace gap8::trace;

namespace {

LoggerCsvReader from_text(const std::string& text) {
    return LoggerCsvReader(std::make_unique<std::istringstream>(text), "t.csv");
}

/// A header as the device writes it, then `labels` and `rows`.
std::string device_csv(const std::string& labels, const std::string& rows, int samples = 2) {
    return "RocketLogger CSV File\nFile Version,3\nBlock Size,2\nBlock Count,1                   \n"
           "Sample Count," +
           std::to_string(samples) +
           "                   \nSample Rate,1000\nMAC Address,12:34:56:78:90:ab\n"
           "Start Time,Wed May 10 09:05:17 2017\nComment,This is a comment\n\n" +
           labels + "\n" + rows;
}

} // namespace

TEST_CASE("logger CSV: gap8sim's own written and read back, raw values and header", "[trace][csv]") {
    SyntheticSpec spec;
    spec.samples = 2500; // 2.5 blocks: the last one partial, as a file cut after a block is not
    Trace t = synthetic_trace(spec);
    t.info.start_nsec = 123456789;
    std::string path = (std::filesystem::temp_directory_path() / "gap8_logger_roundtrip.csv").string();
    {
        LoggerCsvWriter w(path, t.info);
        for (size_t r = 0; r < t.rows(); ++r)
            w.add_row(t.row(r));
        w.finish();
    }
    CHECK(input_format(path) == FileFormat::LoggerCsv);
    LoggerCsvReader reader(path);
    Trace back = read_all(reader);
    CHECK(back.values == t.values);
    const TraceInfo &a = t.info, &b = back.info;
    CHECK(b.file_version == a.file_version);
    CHECK(b.sample_rate_Hz == a.sample_rate_Hz);
    CHECK(b.block_size == a.block_size);
    CHECK(b.comment == a.comment);
    CHECK(b.mac == a.mac);
    CHECK(b.start_sec == a.start_sec);
    CHECK(b.start_nsec == a.start_nsec); // from the first block's timestamp
    REQUIRE(b.channels.size() == a.channels.size());
    for (size_t k = 0; k < a.channels.size(); ++k) {
        INFO(a.channels[k].name);
        CHECK(b.channels[k].name == a.channels[k].name);
        CHECK(b.channels[k].unit == a.channels[k].unit);
        CHECK(b.channels[k].scale == a.channels[k].scale);
        CHECK(b.channels[k].link == a.channels[k].link);
    }
    CHECK(reader.stated_samples() == 2500);
    CHECK(reader.stated_blocks() == 3);
    CHECK(reader.warnings().empty());
    // load_trace and the stats read it like the .rld.
    TraceStats s = compute_stats(*open_trace(path));
    CHECK(s.samples == 2500);
    CHECK(s.layers.size() == 3);
}

TEST_CASE("logger CSV: as the RocketLogger writes it (1.x order, padded counts)", "[trace][csv]") {
    LoggerCsvReader r = from_text(device_csv(",DI1,I1L_valid,I1H [nA],I1L [10pA],V1 [10nV],V2 [10nV],DT [ns]",
                                             "1494407117.447893955,0,1,3647,-357,-593019865,-593012031,"
                                             "1000000\n,1,1,3650,-350,-593019000,-593012000,1000000\n"));
    const TraceInfo& info = r.info();
    CHECK(info.file_version == 3);
    CHECK(info.sample_rate_Hz == 1000);
    CHECK(info.comment == "This is a comment");
    CHECK(info.mac == std::array<uint8_t, 6>{0x12, 0x34, 0x56, 0x78, 0x90, 0xab});
    CHECK(info.start_sec == 1494407117);
    CHECK(info.start_nsec == 447893955);
    REQUIRE(info.channels.size() == 7);
    CHECK(info.channels[0].unit == Unit::Binary);
    CHECK(info.channels[1].unit == Unit::RangeValid);
    CHECK(info.channels[2].scale == -9);
    CHECK(info.channels[3].scale == -11);
    CHECK(info.channels[3].link == 1); // I1L -> I1L_valid
    CHECK(info.channels[2].link == kNoLink);
    CHECK(info.channels[4].unit == Unit::Volt);
    CHECK(info.channels[4].scale == -8);
    CHECK(info.channels[6].unit == Unit::Second);
    CHECK(info.channels[6].scale == -9);
    std::vector<int64_t> row;
    REQUIRE(r.next_row(row));
    CHECK(row == std::vector<int64_t>{0, 1, 3647, -357, -593019865, -593012031, 1000000});
    REQUIRE(r.next_row(row));
    CHECK_FALSE(r.next_row(row));
    CHECK(r.warnings().empty());
}

TEST_CASE("logger CSV: a cut recording warns, a broken layout is an error naming the line", "[trace][csv]") {
    const std::string labels = ",DI1,V1 [10nV]";
    LoggerCsvReader cut = from_text(device_csv(labels, "1494407117.447893955,0,5\n", 2));
    std::vector<int64_t> row;
    while (cut.next_row(row)) {
    }
    REQUIRE(cut.warnings().size() == 1);
    CHECK_THAT(cut.warnings()[0], Catch::Contains("Sample Count is 2, the file holds 1 rows"));

    auto fails = [&](const std::string& text, const std::string& what) {
        INFO(text);
        auto read = [&] {
            LoggerCsvReader r = from_text(text);
            std::vector<int64_t> v;
            while (r.next_row(v)) {
            }
        };
        CHECK_THROWS_WITH(read(), Catch::Contains(what));
    };
    fails("time_s,V1_V\n", "line 1: the first line is not \"RocketLogger CSV File\"");
    fails(device_csv(labels, ",2,5\n"), "line 12: column 2 (DI1): 2 is not 0 or 1");
    fails(device_csv(labels, ",0,5.5\n"), "line 12: column 3 (V1): \"5.5\" is not an integer");
    fails(device_csv(labels, ",0\n"), "line 12: 2 fields, the labels have 3");
    fails(device_csv(labels, ",0,3000000000\n"), "out of range");
    fails(device_csv(",V1 [10nV],DI1", ""), "a binary channel after an analog one");
    fails(device_csv(",V1 [10xV]", ""), "unit \"10xV\" is not one the logger writes");
    fails(device_csv(",V1 [10nV],V1 [10nV]", ""), "a second column of that name");
    fails(device_csv("DI1,V1 [10nV]", ""), "do not start with ','");
    fails(device_csv(labels, "12.5,0,5\n"), "is not a timestamp");
    std::string no_rate = device_csv(labels, "");
    no_rate.replace(no_rate.find("Sample Rate,1000\n"), 17, "");
    fails(no_rate, "the header has no Sample Rate");
    std::string bad_time = device_csv(labels, "");
    bad_time.replace(bad_time.find("Wed May"), 7, "Wed Mai");
    fails(bad_time, "Start Time");
}
