// RV32M on the simulator against host references computed in 64/128-bit
// arithmetic, including the spec's results for division by zero and overflow
// (unprivileged spec 20191213, table 7.1).
#include <catch2/catch.hpp>

#include <climits>
#include <fmt/format.h>
#include <random>
#include <string>
#include <vector>

#include "tests/support/encode.h"
#include "tests/support/test_machine.h"

using namespace gap8;
using namespace gap8::test;

namespace {

using i64 = int64_t;
using i128 = __int128;

int64_t sx(uint32_t v) { return int32_t(v); } // sign-extend to 64 bits
uint32_t lo(i128 v) { return uint32_t(uint64_t(v)); }
uint32_t hi(i128 v) { return uint32_t(uint64_t(v >> 32)); }

// References written from the spec's definitions, not from the simulator's code.
uint32_t ref_mul(uint32_t a, uint32_t b) { return lo(i128(a) * i128(b)); }
uint32_t ref_mulh(uint32_t a, uint32_t b) { return hi(i128(sx(a)) * i128(sx(b))); }
uint32_t ref_mulhsu(uint32_t a, uint32_t b) { return hi(i128(sx(a)) * i128(uint64_t(b))); }
uint32_t ref_mulhu(uint32_t a, uint32_t b) { return hi(i128(uint64_t(a)) * i128(uint64_t(b))); }
uint32_t ref_div(uint32_t a, uint32_t b) {
    if (b == 0) return 0xFFFFFFFF;           // -1
    return uint32_t(int64_t(sx(a) / sx(b))); // 64-bit: INT_MIN / -1 = 2^31 wraps to INT_MIN
}
uint32_t ref_divu(uint32_t a, uint32_t b) { return b == 0 ? 0xFFFFFFFF : a / b; }
uint32_t ref_rem(uint32_t a, uint32_t b) {
    if (b == 0) return a;
    return uint32_t(int64_t(sx(a) % sx(b))); // sign of the dividend; INT_MIN % -1 = 0
}
uint32_t ref_remu(uint32_t a, uint32_t b) { return b == 0 ? a : a % b; }

struct MCase {
    const char* name;
    uint32_t (*enc)(uint32_t, uint32_t, uint32_t);
    uint32_t (*ref)(uint32_t, uint32_t);
    uint32_t rd;
};
// One program computes all eight on x11, x12 into x13..x20.
const MCase kOps[] = {
    {"mul", mul, ref_mul, 13},       {"mulh", mulh, ref_mulh, 14}, {"mulhsu", mulhsu, ref_mulhsu, 15},
    {"mulhu", mulhu, ref_mulhu, 16}, {"div", div, ref_div, 17},    {"divu", divu, ref_divu, 18},
    {"rem", rem, ref_rem, 19},       {"remu", remu, ref_remu, 20},
};

class MulDivMachine {
  public:
    MulDivMachine() {
        std::vector<uint32_t> p;
        for (const MCase& op : kOps)
            p.push_back(op.enc(op.rd, 11, 12));
        p.push_back(kEbreak);
        m_.load_words(p);
    }
    /// Runs the eight instructions on (a, b); results by op index.
    std::vector<uint32_t> run(uint32_t a, uint32_t b) {
        m_.soc().fc().reset(TestMachine::kCodeBase);
        m_.x(11) = a, m_.x(12) = b;
        m_.run();
        REQUIRE(m_.ended_on_ebreak());
        std::vector<uint32_t> out;
        for (const MCase& op : kOps)
            out.push_back(m_.x(op.rd));
        return out;
    }
    TestMachine& machine() { return m_; }

  private:
    TestMachine m_;
};

/// Mismatches of all eight ops over `pairs`, the first few spelled out.
std::string sweep(MulDivMachine& mm, const std::vector<std::pair<uint32_t, uint32_t>>& pairs) {
    std::string bad;
    int n = 0;
    for (auto [a, b] : pairs) {
        std::vector<uint32_t> got = mm.run(a, b);
        for (size_t i = 0; i < std::size(kOps); ++i) {
            uint32_t want = kOps[i].ref(a, b);
            if (got[i] != want && n++ < 8)
                bad += fmt::format("{}(0x{:x}, 0x{:x}) = 0x{:x}, want 0x{:x}; ", kOps[i].name, a, b, got[i],
                                   want);
        }
    }
    return bad;
}

const uint32_t kEdges[] = {0,          1,          2,          3,          0xFFFFFFFF,
                           0xFFFFFFFE, 0x80000000, 0x80000001, 0x7FFFFFFF, 0x7FFFFFFE,
                           0x0000FFFF, 0x00010000, 0xFFFF0000, 0x12345678};

uint32_t spread(std::mt19937& rng) {
    // Uniform words, plus shorter magnitudes of both signs so that quotients are not all 0 or 1.
    uint32_t v = rng();
    switch (rng() % 3) {
    case 0: return v;
    case 1: return v >> (rng() % 32);
    default: return uint32_t(-int32_t(v >> (1 + rng() % 31)));
    }
}

} // namespace

TEST_CASE("rv32m: the references agree with the spec's table 7.1", "[isa]") {
    CHECK(ref_div(7, 0) == 0xFFFFFFFF);
    CHECK(ref_divu(7, 0) == 0xFFFFFFFF);
    CHECK(ref_rem(7, 0) == 7);
    CHECK(ref_remu(0x80000000, 0) == 0x80000000);
    CHECK(ref_div(0x80000000, 0xFFFFFFFF) == 0x80000000);
    CHECK(ref_rem(0x80000000, 0xFFFFFFFF) == 0);
    CHECK(ref_div(uint32_t(-7), 2) == uint32_t(-3)); // rounds toward zero
    CHECK(ref_rem(uint32_t(-7), 2) == uint32_t(-1)); // sign of the dividend
    CHECK(ref_rem(7, uint32_t(-2)) == 1);
    CHECK(ref_mulh(0x80000000, 0x80000000) == 0x40000000);
    CHECK(ref_mulhsu(0xFFFFFFFF, 0xFFFFFFFF) == 0xFFFFFFFF); // -1 * (2^32 - 1) = -(2^32) + 1
    CHECK(ref_mulhu(0xFFFFFFFF, 0xFFFFFFFF) == 0xFFFFFFFE);
}

TEST_CASE("rv32m: division by zero and overflow give the spec's results", "[isa]") {
    MulDivMachine mm;
    for (uint32_t a : {0u, 1u, 0x80000000u, 0x7FFFFFFFu, 0xFFFFFFFFu, 0x12345678u}) {
        INFO(fmt::format("a = 0x{:x}, b = 0", a));
        std::vector<uint32_t> r = mm.run(a, 0);
        CHECK(r[0] == 0);          // mul
        CHECK(r[4] == 0xFFFFFFFF); // div -> -1
        CHECK(r[5] == 0xFFFFFFFF); // divu -> 2^32 - 1
        CHECK(r[6] == a);          // rem -> dividend
        CHECK(r[7] == a);          // remu -> dividend
    }
    std::vector<uint32_t> r = mm.run(0x80000000, 0xFFFFFFFF); // INT_MIN / -1
    CHECK(r[4] == 0x80000000);
    CHECK(r[6] == 0);
    CHECK(r[5] == 0); // divu: 2^31 / (2^32 - 1)
    CHECK(r[7] == 0x80000000);
    CHECK(r[0] == 0x80000000); // mul: -2^31 * -1 wraps
    CHECK(r[1] == 0);          // mulh: +2^31, high word 0
    CHECK(r[2] == 0x80000000); // mulhsu: -2^31 * (2^32 - 1)
    CHECK(r[3] == 0x7FFFFFFF); // mulhu
}

TEST_CASE("rv32m: all edge pairs against the host", "[isa]") {
    MulDivMachine mm;
    std::vector<std::pair<uint32_t, uint32_t>> pairs;
    for (uint32_t a : kEdges)
        for (uint32_t b : kEdges)
            pairs.emplace_back(a, b);
    CHECK(sweep(mm, pairs) == "");
}

TEST_CASE("rv32m: 1000 random pairs against the host", "[isa]") {
    MulDivMachine mm;
    std::mt19937 rng(0x5EED);
    std::vector<std::pair<uint32_t, uint32_t>> pairs;
    for (int i = 0; i < 1000; ++i) {
        uint32_t a = spread(rng);
        pairs.emplace_back(a, spread(rng));
    }
    CHECK(sweep(mm, pairs) == "");
}

TEST_CASE("rv32m: destination aliasing a source", "[isa]") {
    TestMachine m;
    m.load_words({mul(11, 11, 12), div(12, 12, 12), rem(13, 13, 13), mulhu(14, 14, 14), kEbreak});
    m.x(11) = 0x10001, m.x(12) = 0x7FFFFFFF, m.x(13) = 0xFFFFFFF9, m.x(14) = 0x80000000;
    m.run();
    REQUIRE(m.ended_on_ebreak());
    CHECK(m.x(11) == 0x7FFEFFFF); // 0x10001 * 0x7FFFFFFF = 0x8000_7FFE_FFFF: the low word
    CHECK(m.x(12) == 1);
    CHECK(m.x(13) == 0);
    CHECK(m.x(14) == 0x40000000);
}
