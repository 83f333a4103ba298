// Byte-level checks of a written .rld: every lead-in field (§1.1), the comment (§1.2), every channel
// entry (§1.3) and the block layout (§1.5) at its offset.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "sim/trace/rld_format.h"
#include "sim/trace/rld_writer.h"

using namespace gap8::trace;

namespace {

std::string temp_path(const std::string& name) {
    auto dir = std::filesystem::path(GAP8SIM_BINARY_DIR) / "tests" / "trace_tmp";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

std::vector<uint8_t> bytes_of(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
}

uint64_t le(const std::vector<uint8_t>& b, size_t at, int n) {
    uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i)
        v = v << 8 | b.at(at + i);
    return v;
}

TraceInfo sim_info() {
    TraceInfo info;
    info.file_version = 4;
    info.sample_rate_Hz = 1000;
    info.block_size = 1000;
    info.comment = "Sampled using the RocketLogger"; // 30 chars -> 32 bytes
    info.mac = {0x12, 0x34, 0x56, 0x78, 0x90, 0xab};
    info.start_sec = 1494407117;
    info.start_nsec = 438817080;
    info.channels = sim_channels(4);
    return info;
}

/// How many temporaries of `path` (PATH.XXXXXX.partial, AtomicFile) exist.
int temporaries_of(const std::string& path) {
    const std::filesystem::path p(path);
    const std::string prefix = p.filename().string() + ".";
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(p.parent_path())) {
        const std::string name = e.path().filename().string();
        n += name.starts_with(prefix) && name.ends_with(".partial");
    }
    return n;
}

} // namespace

TEST_CASE("RLD v4 header: every lead-in field at its offset", "[rld]") {
    std::string path = temp_path("header_v4.rld");
    TraceInfo info = sim_info();
    RldWriter w(path, info);
    std::vector<int64_t> row(info.channels.size(), 0);
    for (int i = 0; i < 2000; ++i)
        w.add_row(row);
    w.finish();
    auto b = bytes_of(path);
    size_t header = 56 + 32 + 28 * 14;
    REQUIRE(header == 480);
    size_t row_bytes = 4 + 6 * 4, block = 32 + 1000 * row_bytes;
    REQUIRE(b.size() == header + 2 * block);
    CHECK(std::memcmp(b.data(), "%RLD", 4) == 0);
    CHECK(le(b, 0x00, 4) == 0x444C5225);
    CHECK(le(b, 0x04, 2) == 4);
    CHECK(le(b, 0x06, 2) == header);
    CHECK(le(b, 0x08, 4) == 1000);
    CHECK(le(b, 0x0C, 4) == 2);
    CHECK(le(b, 0x10, 8) == 2000);
    CHECK(le(b, 0x18, 2) == 1000);
    for (int i = 0; i < 6; ++i)
        CHECK(b[0x1A + i] == info.mac[i]); // display order
    CHECK(le(b, 0x20, 8) == 1494407117);
    CHECK(le(b, 0x28, 8) == 438817080);
    CHECK(le(b, 0x30, 4) == 32);
    CHECK(le(b, 0x34, 2) == 8);
    CHECK(le(b, 0x36, 2) == 6);
    CHECK(std::string((const char*)b.data() + 0x38, 30) == info.comment);
    CHECK(b[0x38 + 30] == 0);
    CHECK(b[0x38 + 31] == 0);
}

TEST_CASE("RLD v4 channel table: binary first, units, scales, sizes, links, names", "[rld]") {
    std::string path = temp_path("table_v4.rld");
    TraceInfo info = sim_info();
    RldWriter w(path, info);
    w.finish();
    auto b = bytes_of(path);
    struct Expected {
        const char* name;
        uint32_t unit;
        int32_t scale;
        uint16_t size, link;
    };
    const Expected table[] = {
        {"DI1", 3, 0, 0, 0xFFFF},       {"DI2", 3, 0, 0, 0xFFFF},       {"DI3", 3, 0, 0, 0xFFFF},
        {"DI4", 3, 0, 0, 0xFFFF},       {"DI5", 3, 0, 0, 0xFFFF},       {"DI6", 3, 0, 0, 0xFFFF},
        {"I1L_valid", 4, 0, 0, 0xFFFF}, {"I2L_valid", 4, 0, 0, 0xFFFF}, {"V1", 1, -8, 4, 0xFFFF},
        {"V2", 1, -8, 4, 0xFFFF},       {"I1L", 2, -11, 4, 6},          {"I1H", 2, -9, 4, 0xFFFF},
        {"I2L", 2, -11, 4, 7},          {"I2H", 2, -9, 4, 0xFFFF}};
    for (size_t i = 0; i < 14; ++i) {
        size_t at = 88 + 28 * i;
        INFO("channel " << i);
        CHECK(le(b, at, 4) == table[i].unit);
        CHECK((int32_t)le(b, at + 4, 4) == table[i].scale);
        CHECK(le(b, at + 8, 2) == table[i].size);
        CHECK(le(b, at + 10, 2) == table[i].link);
        char name[17] = {};
        std::memcpy(name, b.data() + at + 12, 16);
        CHECK(std::string(name) == table[i].name);
        for (size_t k = std::strlen(table[i].name); k < 16; ++k)
            CHECK(b[at + 12 + k] == 0); // NUL padded
    }
    // No data written: zero blocks, zero samples, and the file ends at the header.
    CHECK(le(b, 0x0C, 4) == 0);
    CHECK(le(b, 0x10, 8) == 0);
    CHECK(b.size() == 480);
}

TEST_CASE("RLD header length for the v4 default set is 536 (spec §1.11)", "[rld]") {
    TraceInfo info = sim_info();
    info.channels = sim_channels(4);
    info.channels.insert(info.channels.begin() + 10, {{"V3", Unit::Volt, -8}, {"V4", Unit::Volt, -8}});
    for (auto& ch : info.channels)
        if (ch.link != kNoLink) ch.link = ch.name == "I1L" ? 6 : 7;
    CHECK(header_bytes(info) == 536);
    CHECK(row_bytes(info) == 36);
    CHECK(block_bytes(info) == 36032);
    CHECK(comment_field_bytes("") == 4);
    CHECK(comment_field_bytes("This is a comment") == 20);
    CHECK(comment_field_bytes(std::string(35, 'x')) == 36);
}

TEST_CASE("RLD blocks: timestamps per block at the real ADC rate, packed bits, int32 values", "[rld]") {
    std::string path = temp_path("blocks_v4.rld");
    TraceInfo info = sim_info();
    info.block_size = 4;
    RldWriter w(path, info);
    std::vector<int64_t> row(info.channels.size(), 0);
    for (int s = 0; s < 8; ++s) {
        for (size_t k = 0; k < 8; ++k)
            row[k] = (s >> (k % 3)) & 1;
        for (size_t k = 8; k < row.size(); ++k)
            row[k] = -1000 * s - (int64_t)k;
        w.add_row(row);
    }
    w.finish();
    auto b = bytes_of(path);
    size_t header = 480, row_bytes = 28, block = 32 + 4 * row_bytes;
    REQUIRE(b.size() == header + 2 * block);
    for (int k = 0; k < 2; ++k) {
        size_t at = header + k * block;
        // 4 samples at 1.00352 ms = 4.01408 ms per block.
        int64_t offset_ns = 4014080 * k;
        CHECK((int64_t)le(b, at, 8) == 1494407117);
        CHECK((int64_t)le(b, at + 8, 8) == 438817080 + offset_ns);
        CHECK((int64_t)le(b, at + 16, 8) == 0);
        CHECK((int64_t)le(b, at + 24, 8) == offset_ns);
        for (int r = 0; r < 4; ++r) {
            int s = 4 * k + r;
            size_t rat = at + 32 + r * row_bytes;
            uint32_t word = 0;
            for (int bit = 0; bit < 8; ++bit)
                word |= uint32_t((s >> (bit % 3)) & 1) << bit;
            CHECK(le(b, rat, 4) == word); // bits above nb are 0
            for (int a = 0; a < 6; ++a)
                CHECK((int32_t)le(b, rat + 4 + 4 * a, 4) == -1000 * s - (8 + a));
        }
    }
}

TEST_CASE("RLD without binary channels has no binary word (bug #57)", "[rld]") {
    std::string path = temp_path("analog_only.rld");
    TraceInfo info = sim_info();
    info.channels = {{"V1", Unit::Volt, -8}};
    info.block_size = 2;
    RldWriter w(path, info);
    for (int64_t v : {1, 2, 3, 4})
        w.add_row(std::vector<int64_t>{v});
    w.finish();
    auto b = bytes_of(path);
    size_t header = 56 + 32 + 28;
    REQUIRE(b.size() == header + 2 * (32 + 2 * 4));
    CHECK(le(b, header + 32, 4) == 1);
    CHECK(le(b, header + 36, 4) == 2);
}

TEST_CASE("RLD writer: partial last block padded or dropped, no file without finish()", "[rld]") {
    TraceInfo info = sim_info();
    info.channels = {{"V1", Unit::Volt, -8}};
    info.block_size = 4;
    std::string pad = temp_path("tail_pad.rld"), drop = temp_path("tail_drop.rld"),
                gone = temp_path("gone.rld");
    {
        RldWriter w(pad, info, TailPolicy::PadWithLast);
        for (int64_t v = 1; v <= 6; ++v)
            w.add_row(std::vector<int64_t>{v});
        w.finish();
        CHECK(w.tail_samples() == 2);
        CHECK(w.samples_written() == 8);
    }
    auto b = bytes_of(pad);
    size_t header = 56 + 32 + 28, block = 32 + 16;
    REQUIRE(b.size() == header + 2 * block);
    CHECK(le(b, 0x10, 8) == 8);
    CHECK(le(b, header + block + 32 + 12, 4) == 6); // the last sample repeated
    {
        RldWriter w(drop, info, TailPolicy::Drop);
        for (int64_t v = 1; v <= 6; ++v)
            w.add_row(std::vector<int64_t>{v});
        w.finish();
        CHECK(w.tail_samples() == 2);
    }
    CHECK(bytes_of(drop).size() == header + block);
    std::filesystem::remove(gone);
    {
        RldWriter w(gone, info);
        w.add_row(std::vector<int64_t>{1});
        CHECK(temporaries_of(gone) == 1);
    }
    CHECK_FALSE(std::filesystem::exists(gone));
    CHECK(temporaries_of(gone) == 0);
}

TEST_CASE("RLD writer refuses what the format cannot hold", "[rld]") {
    std::string path = temp_path("bad.rld");
    TraceInfo info = sim_info();
    auto refuses = [&](TraceInfo i, const char* what) {
        INFO(what);
        CHECK_THROWS_WITH(RldWriter(path, i), Catch::Contains(what));
    };
    TraceInfo dup = info;
    dup.channels[9].name = "V1";
    refuses(dup, "duplicate name");
    TraceInfo order = info;
    std::swap(order.channels[0], order.channels[8]);
    refuses(order, "binary channels must come before");
    TraceInfo unit = info;
    unit.channels[8].unit = Unit(42);
    refuses(unit, "unit 42 is not defined");
    TraceInfo dt = info;
    dt.file_version = 3;
    dt.channels.push_back({"DT", Unit::Second, -9});
    refuses(dt, "unit 10 is not defined in version 3");
    TraceInfo longname = info;
    longname.channels[8].name = "a_very_long_name_";
    refuses(longname, "1 to 15 characters");
    TraceInfo link = info;
    link.channels[10].link = 0; // DI1 is not a range-valid channel
    refuses(link, "valid link 0");
    TraceInfo comment = info;
    comment.comment = "caf\xc3\xa9";
    refuses(comment, "printable ASCII");
    TraceInfo scale = info;
    scale.channels[8].scale = -7;
    refuses(scale, "scale -7 is not one the format defines");
    RldWriter w(path, info);
    std::vector<int64_t> row(info.channels.size(), 0);
    row[8] = int64_t(1) << 31;
    CHECK_THROWS_WITH(w.add_row(row), Catch::Contains("does not fit"));
    CHECK_FALSE(std::filesystem::exists(path));
}

TEST_CASE("RLD writer: a block of 1 to 64000 samples, written a row at a time", "[rld]") {
    std::string path = temp_path("block_bound.rld");
    TraceInfo info = sim_info();
    info.channels = {{"V1", Unit::Volt, -8}};
    // A reader accepts 2^32 - 1 (a header-only file may claim it); a writer refuses it before it opens the
    // file (it once reserved block_size x row bytes, 154 GB for the default channels, and died of bad_alloc).
    for (uint32_t block : {kMaxWriterBlockSize + 1, 0xFFFFFFFFu, 0u}) {
        info.block_size = block;
        CHECK_THROWS_WITH(
            RldWriter(path, info),
            Catch::Contains(fmt::format("cannot write: block size {} samples (1 ... 64000", block)));
        CHECK_FALSE(std::filesystem::exists(path + ".partial"));
    }
    // The largest, dropped: the rows already in the file are cut off again.
    info.block_size = kMaxWriterBlockSize;
    {
        RldWriter w(path, info, TailPolicy::Drop);
        for (int64_t v = 1; v <= 3; ++v)
            w.add_row(std::vector<int64_t>{v});
        w.finish();
        CHECK(w.samples_written() == 0);
    }
    CHECK(bytes_of(path).size() == 56 + 32 + 28);
}

TEST_CASE("writable_block_size: a reader's block size, or the logger's at 1 Hz", "[rld]") {
    TraceInfo info;
    info.sample_rate_Hz = 1000;
    info.block_size = 64000;
    CHECK(writable_block_size(info) == 64000);
    info.block_size = 7;
    CHECK(writable_block_size(info) == 7);
    info.block_size = 64001;
    CHECK(writable_block_size(info) == 1000);
    info.block_size = 0xFFFFFFFF;
    CHECK(writable_block_size(info) == 1000);
    info.sample_rate_Hz = 64000;
    CHECK(writable_block_size(info) == 64000);
}
