// Write -> read round trips of .rld files, bit-exact, for each version and channel set.
#include <catch2/catch.hpp>

#include <filesystem>

#include "sim/trace/rld_format.h"
#include "sim/trace/rld_reader.h"
#include "sim/trace/rld_writer.h"
#include "sim/trace/synthetic_trace.h"

using namespace gap8::trace;

namespace {

std::string temp_path(const std::string& name) {
    auto dir = std::filesystem::path(GAP8SIM_BINARY_DIR) / "tests" / "trace_tmp";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

/// Values that use the whole int32 range, all bit patterns of the binary channels.
Trace pattern_trace(TraceInfo info, uint64_t rows) {
    Trace t;
    t.info = std::move(info);
    uint64_t x = 0x9E3779B97F4A7C15ull;
    for (uint64_t r = 0; r < rows; ++r)
        for (const Channel& ch : t.info.channels) {
            x ^= x << 13, x ^= x >> 7, x ^= x << 17;
            t.values.push_back(ch.binary() ? (int64_t)(x & 1) : (int64_t)(int32_t)(uint32_t)x);
        }
    bool analog = t.info.binary_count() < t.info.channels.size();
    if (rows > 1 && analog)
        t.values[t.info.binary_count()] = INT32_MIN, t.values[t.values.size() - 1] = INT32_MAX;
    return t;
}

void round_trip(const Trace& t, const std::string& name) {
    std::string path = temp_path(name);
    {
        RldWriter w(path, t.info);
        for (size_t r = 0; r < t.rows(); ++r)
            w.add_row(t.row(r));
        w.finish();
        REQUIRE(w.tail_samples() == 0);
    }
    RldReader reader(path);
    Trace back = read_all(reader);
    const TraceInfo &a = t.info, &b = back.info;
    CHECK(b.file_version == a.file_version);
    CHECK(b.sample_rate_Hz == a.sample_rate_Hz);
    CHECK(b.block_size == a.block_size);
    CHECK(b.comment == a.comment);
    CHECK(b.mac == a.mac);
    CHECK(b.start_sec == a.start_sec);
    CHECK(b.start_nsec == a.start_nsec);
    REQUIRE(b.channels.size() == a.channels.size());
    for (size_t k = 0; k < a.channels.size(); ++k) {
        CHECK(b.channels[k].name == a.channels[k].name);
        CHECK(b.channels[k].unit == a.channels[k].unit);
        CHECK(b.channels[k].scale == a.channels[k].scale);
        CHECK(b.channels[k].link == a.channels[k].link);
    }
    CHECK(reader.counts().sample_count == t.rows());
    CHECK(reader.warnings().empty());
    CHECK(back.values == t.values); // bit-exact
}

} // namespace

TEST_CASE("RLD round trip: the simulation channel set, versions 4 and 3", "[rld]") {
    for (uint16_t version : {4, 3}) {
        SECTION("version " + std::to_string(version)) {
            SyntheticSpec spec;
            spec.file_version = version;
            Trace t = synthetic_trace(spec);
            round_trip(t, "rt_sim_v" + std::to_string(version) + ".rld");
            TraceInfo info = t.info;
            round_trip(pattern_trace(info, 3000), "rt_pattern_v" + std::to_string(version) + ".rld");
        }
    }
}

TEST_CASE("RLD round trip: other channel sets", "[rld]") {
    TraceInfo info;
    info.block_size = 7;
    info.sample_rate_Hz = 64000;
    info.start_sec = -5; // before 1970 is representable
    info.start_nsec = 999999999;
    SECTION("analog only (no binary word)") {
        info.channels = {{"V1", Unit::Volt, -8}, {"DT", Unit::Second, -9}, {"T", Unit::DegC, -3}};
        round_trip(pattern_trace(info, 70), "rt_analog.rld");
    }
    SECTION("binary only") {
        info.channels = {{"DI1", Unit::Binary, 0}, {"DI2", Unit::Binary, 0}};
        round_trip(pattern_trace(info, 14), "rt_binary.rld");
    }
    SECTION("33 binary channels: two binary words per row") {
        for (int i = 0; i < 33; ++i)
            info.channels.push_back({std::string("B").append(std::to_string(i)), Unit::Binary, 0});
        info.channels.push_back({"I", Unit::Ampere, -9});
        CHECK(row_bytes(info) == 12);
        round_trip(pattern_trace(info, 21), "rt_33bin.rld");
    }
    SECTION("block size 1, rate 1, long comment") {
        info.block_size = 1;
        info.sample_rate_Hz = 1;
        info.comment = std::string(35, 'c');
        info.channels = {{"V1", Unit::Volt, -8}, {"U", Unit::Undefined, 0}, {"N", Unit::Unitless, 0}};
        round_trip(pattern_trace(info, 5), "rt_min_block.rld");
    }
}

TEST_CASE("RLD block timestamps advance by one block at the real ADC rate", "[rld]") {
    SyntheticSpec spec;
    Trace t = synthetic_trace(spec);
    std::string path = temp_path("rt_times.rld");
    RldWriter w(path, t.info);
    for (size_t r = 0; r < t.rows(); ++r)
        w.add_row(t.row(r));
    w.finish();
    RldReader reader(path);
    std::vector<int64_t> row;
    std::vector<BlockTime> times;
    uint64_t n = 0;
    while (reader.next_row(row))
        if (n++ % t.info.block_size == 0) times.push_back(reader.block_time());
    REQUIRE(times.size() == 3);
    for (size_t k = 0; k < 3; ++k) {
        // 1000 samples × 1.00352 ms = 1.00352 s, the spacing Python's relative time assumes.
        int64_t ns = (int64_t)k * 1003520000;
        CHECK(times[k].monotonic_sec * 1000000000 + times[k].monotonic_nsec == ns);
        CHECK((times[k].realtime_sec - t.info.start_sec) * 1000000000 + times[k].realtime_nsec -
                  t.info.start_nsec ==
              ns);
    }
}
