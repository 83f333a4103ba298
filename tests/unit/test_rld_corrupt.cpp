// Each consistency rule of rocketlogger.md §1.6 (and the reader's own checks) broken in turn: the reader
// throws an RldError naming the byte offset and the rule.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "sim/trace/rld_format.h"
#include "sim/trace/rld_reader.h"
#include "sim/trace/rld_writer.h"
#include "sim/trace/synthetic_trace.h"

using namespace gap8::trace;

namespace {

std::vector<uint8_t> good_file(TraceInfo* info_out = nullptr) {
    auto dir = std::filesystem::path(GAP8SIM_BINARY_DIR) / "tests" / "trace_tmp";
    std::filesystem::create_directories(dir);
    // One file per process: CTest runs each test case as its own process, in parallel, and a shared name
    // let one case's writer rename (or remove) the .partial of another's.
    std::string path = (dir / ("corrupt_base_" + std::to_string(getpid()) + ".rld")).string();
    SyntheticSpec spec;
    spec.block_size = 100;
    spec.samples = 300;
    Trace t = synthetic_trace(spec);
    RldWriter w(path, t.info);
    for (size_t r = 0; r < t.rows(); ++r)
        w.add_row(t.row(r));
    w.finish();
    if (info_out) *info_out = t.info;
    std::ifstream f(path, std::ios::binary);
    std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(f), {}};
    std::filesystem::remove(path);
    return bytes;
}

void read_all_of(const std::vector<uint8_t>& bytes) {
    auto in = std::make_unique<std::istringstream>(std::string(bytes.begin(), bytes.end()));
    RldReader r(std::move(in), bytes.size(), "corrupt.rld");
    std::vector<int64_t> row;
    while (r.next_row(row)) {
    }
}

void expect_error(const std::vector<uint8_t>& bytes, uint64_t offset, const std::string& rule) {
    INFO("expected: " << rule);
    try {
        read_all_of(bytes);
        FAIL("no error");
    } catch (const RldError& e) {
        INFO(e.what());
        CHECK(e.file == "corrupt.rld");
        CHECK(e.offset == offset);
        CHECK_THAT(e.rule, Catch::Contains(rule));
        CHECK_THAT(std::string(e.what()),
                   Catch::StartsWith("corrupt.rld: byte " + std::to_string(offset) + ": "));
    }
}

void put(std::vector<uint8_t>& b, size_t at, uint64_t v, int n) {
    for (int i = 0; i < n; ++i)
        b[at + i] = uint8_t(v >> (8 * i));
}

} // namespace

TEST_CASE("RLD reader accepts the good file", "[rld]") { CHECK_NOTHROW(read_all_of(good_file())); }

TEST_CASE("RLD reader: lead-in rules", "[rld]") {
    const auto good = good_file();
    auto b = good;
    b[0] ^= 0xA5;
    expect_error(b, 0, "bad magic");
    b = good;
    put(b, 0, kRldOldMagic, 4);
    expect_error(b, 0, "version-1 magic");
    for (uint16_t v : {0, 1, 5, 0xA5 ^ 4}) {
        b = good;
        put(b, 4, v, 2);
        expect_error(b, 4, "unknown file version " + std::to_string(v));
    }
    b = good;
    b[6] ^= 0xA5;
    expect_error(b, 6, "header length mismatch");
    b = good;
    b[0x30] ^= 0x04; // comment length: the table would end elsewhere
    expect_error(b, 6, "header length mismatch");
    b = good;
    b[0x36] += 1; // one more analog channel than the table holds
    expect_error(b, 6, "header length mismatch");
    b = std::vector<uint8_t>(good.begin(), good.begin() + 40);
    expect_error(b, 40, "truncated header");
    b = std::vector<uint8_t>(good.begin(), good.begin() + 100);
    expect_error(b, 100, "truncated header");
}

TEST_CASE("RLD reader: block and sample counts, file size", "[rld]") {
    const auto good = good_file();
    auto b = good;
    b[0x08] ^= 0xA5; // block size
    expect_error(b, 12, "inconsistent number of samples");
    b = good;
    put(b, 0x08, 0, 4);
    expect_error(b, 8, "data block size 0");
    b = good;
    b[0x0C] ^= 0xA5; // block count
    expect_error(b, 12, "inconsistent number of samples");
    b = good;
    b[0x10] ^= 0xA5; // sample count
    expect_error(b, 12, "inconsistent number of samples");
    b = good;
    b[0x10] ^= 0x04; // 296 samples: last block partial -> truncated to 2 blocks, then the size mismatches
    expect_error(b, good.size(), "trailing bytes after the last block");
    b = good;
    b.resize(b.size() - 4);
    expect_error(b, b.size(), "truncated data");
    b = good;
    b.push_back(0);
    expect_error(b, b.size(), "trailing bytes");
}

TEST_CASE("RLD reader: the block count check does not wrap at a sample count near 2^64", "[rld]") {
    TraceInfo info;
    const auto good = good_file(&info);
    auto b = std::vector<uint8_t>(good.begin(), good.begin() + long(header_bytes(info)));
    put(b, 0x0C, 0, 4); // no blocks: the file ends with its header
    put(b, 0x10, 0, 8);
    read_all_of(b); // zero samples in zero blocks: it opens
    // 2^64 - 1 samples of blocks of 100: sample_count + 99 wrapped to 98 in 64 bits, "needing" 0 blocks.
    put(b, 0x10, UINT64_MAX, 8);
    expect_error(b, 12,
                 "inconsistent number of samples: sample_count 18446744073709551615 needs 184467440737095517 "
                 "blocks of 100, block_count is 0");
    put(b, 0x08, 1, 4); // blocks of 1: the quotient is the sample count itself
    expect_error(b, 12, "sample_count 18446744073709551615 needs 18446744073709551615 blocks of 1");
}

TEST_CASE("RLD reader: comment and channel table rules", "[rld]") {
    TraceInfo info;
    const auto good = good_file(&info);
    size_t table = kLeadInBytes + comment_field_bytes(info.comment);
    auto entry = [&](const char* name) { return table + kChannelEntryBytes * info.find(name); };
    auto b = good;
    b[kLeadInBytes + 2] = 0xE9;
    expect_error(b, kLeadInBytes + 2, "comment is not ASCII");
    b = good;
    put(b, entry("V1"), 42, 4);
    expect_error(b, entry("V1"), "unknown unit 42");
    b = good;
    put(b, entry("V2"), 3, 4);
    expect_error(b, entry("V2"), "a binary unit after the binary channels");
    b = good;
    put(b, entry("DI3"), 1, 4);
    expect_error(b, entry("DI3"), "must be binary");
    b = good;
    std::memcpy(b.data() + entry("V2") + 12, "V1", 2);
    expect_error(b, entry("V2") + 12, "duplicate channel name");
    b = good;
    put(b, entry("I1H") + 8, 3, 2);
    expect_error(b, entry("I1H") + 8, "data size 3");
    b = good;
    put(b, entry("DI1") + 8, 4, 2);
    expect_error(b, entry("DI1") + 8, "data size 4");
    b = good;
    put(b, entry("I1L") + 10, 9, 2);
    expect_error(b, entry("I1L") + 10, "valid link 9");
    b = good;
    std::memset(b.data() + entry("V1") + 12, 0, 16);
    expect_error(b, entry("V1") + 12, "empty name");
    b = good;
    b[entry("V1") + 13] = 0x07; // a control byte in the name: refused, and not echoed
    expect_error(b, entry("V1") + 12, "channel 8: name is not printable ASCII");
    b = good;
    put(b, 0x36, 0, 2);
    put(b, 0x34, 0, 2);
    put(b, 6, table, 2);
    b.resize(table);
    expect_error(b, 52, "no channels");
}

TEST_CASE("RLD reader: only the scales rl_file.h defines, binary channels scale 0", "[rld]") {
    TraceInfo info;
    const auto good = good_file(&info);
    size_t table = kLeadInBytes + comment_field_bytes(info.comment);
    auto entry = [&](const char* name) { return table + kChannelEntryBytes * info.find(name); };
    // A fuzzed scale used to give 10^-2^31 V (-inf in `info`) and CSV values of 2^31 digits.
    for (int32_t scale : {-13, -10, -7, -1, 1, 13, INT32_MIN, INT32_MAX, -1000}) {
        auto b = good;
        put(b, entry("V1") + 4, (uint32_t)scale, 4);
        expect_error(b, entry("V1") + 4,
                     "channel 8 'V1': scale " + std::to_string(scale) +
                         " is not one the format defines (-12, -11, -9, -8, -6, -3, 0, 3, "
                         "6, 9, 12)");
    }
    for (int32_t scale : {-12, -11, -9, -8, -6, -3, 0, 3, 6, 9, 12}) {
        auto b = good;
        put(b, entry("I2H") + 4, (uint32_t)scale, 4);
        CHECK_NOTHROW(read_all_of(b));
    }
    auto b = good;
    put(b, entry("DI2") + 4, (uint32_t)-3, 4);
    expect_error(b, entry("DI2") + 4, "channel 1 'DI2': scale -3: a binary channel has scale 0");
}

TEST_CASE("RLD reader: a sample rate of 0 or above 64000 Sps is refused", "[rld]") {
    const auto good = good_file();
    for (uint16_t rate : {0, 64001, 65535}) {
        auto b = good;
        put(b, 0x18, rate, 2);
        expect_error(b, 24, "sample rate " + std::to_string(rate) + " Sps");
    }
}

TEST_CASE("RLD reader: an unaligned comment length is a warning, as in Python", "[rld]") {
    TraceInfo info;
    auto b = good_file(&info);
    // Comment field 48 -> 47 bytes: move the table and the data one byte down.
    size_t field = comment_field_bytes(info.comment);
    b.erase(b.begin() + kLeadInBytes + field - 1);
    put(b, 0x30, field - 1, 4);
    put(b, 6, header_bytes(info) - 1, 2);
    auto in = std::make_unique<std::istringstream>(std::string(b.begin(), b.end()));
    RldReader r(std::move(in), b.size(), "unaligned.rld");
    REQUIRE(r.warnings().size() == 1);
    CHECK_THAT(r.warnings()[0], Catch::Contains("unaligned"));
    CHECK(r.info().comment == info.comment);
}

TEST_CASE("RLD reader: zero blocks of an enormous block size open without allocating them", "[rld]") {
    // Found by the fuzz target: block_count 0 makes the size check independent of the block size.
    auto b = good_file();
    put(b, 0x08, 0xFFFFFFFF, 4);
    put(b, 0x0C, 0, 4);
    put(b, 0x10, 0, 8);
    size_t header = b[6] | b[7] << 8;
    b.resize(header);
    auto in = std::make_unique<std::istringstream>(std::string(b.begin(), b.end()));
    RldReader r(std::move(in), b.size(), "empty.rld");
    std::vector<int64_t> row;
    CHECK_FALSE(r.next_row(row));
    CHECK(r.counts().sample_count == 0);
}
