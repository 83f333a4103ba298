// Xpulpv2 scalar ALU instructions (OP and custom-2 opcodes) on the simulator against host
// references written from the RI5CY / GVSoC definitions: MAC, clip, abs, min/max, extension,
// bit counting, bit fields and the normalising add/multiply.
#include <catch2/catch.hpp>

#include "sim/isa/isa_table.h"
#include "tests/support/encode_xpulp.h"
#include "tests/support/xpulp_sweep.h"

using namespace gap8;
using namespace gap8::test;
using namespace gap8::test::xp;

namespace {

int64_t sx(uint32_t v) { return int32_t(v); }
uint32_t u(int64_t v) { return uint32_t(uint64_t(v)); }
int64_t s16(uint32_t v) { return int16_t(uint16_t(v)); }

uint32_t clamp(int64_t v, int64_t lo, int64_t hi) { return u(v < lo ? lo : v > hi ? hi : v); }

// The bits [offset, offset + size - 1] of a word, cut at bit 31.
uint32_t field_mask(unsigned size_minus_1, unsigned offset) {
    uint32_t m = 0;
    for (unsigned i = offset; i <= offset + size_minus_1 && i < 32; ++i)
        m |= 1u << i;
    return m;
}
uint32_t ref_extractu(uint32_t a, unsigned is3, unsigned is2) { return (a & field_mask(is3, is2)) >> is2; }
uint32_t ref_extract(uint32_t a, unsigned is3, unsigned is2) {
    unsigned top = std::min(is2 + is3, 31u), width = top - is2 + 1;
    uint32_t v = ref_extractu(a, is3, is2);
    if (width < 32 && ((a >> top) & 1)) v |= ~0u << width;
    return v;
}

uint32_t ref_ff1(uint32_t a) {
    for (unsigned i = 0; i < 32; ++i)
        if ((a >> i) & 1) return i;
    return 32;
}
uint32_t ref_fl1(uint32_t a) {
    for (int i = 31; i >= 0; --i)
        if ((a >> i) & 1) return uint32_t(i);
    return 32;
}
uint32_t ref_cnt(uint32_t a) {
    uint32_t n = 0;
    for (; a; a >>= 1)
        n += a & 1;
    return n;
}
uint32_t ref_clb(uint32_t a) {
    if (a == 0) return 0;
    uint32_t sign = a >> 31, n = 0;
    for (int i = 31; i >= 0 && ((a >> i) & 1) == sign; --i)
        ++n;
    return n - 1;
}

std::vector<Case> register_cases() {
    auto rr = [](uint32_t f7, uint32_t f3) { return op_r(f7, f3, a0, a1, a2); };
    auto r1 = [](uint32_t f7, uint32_t f3) { return op_r(f7, f3, a0, a1, 0); };
    return {
        {rr(0b0100001, 0), "p.mac a0, a1, a2", [](const Operands& o) { return o.rd + o.a * o.b; }},
        {rr(0b0100001, 1), "p.msu a0, a1, a2", [](const Operands& o) { return o.rd - o.a * o.b; }},
        {rr(0b0001010, 5), "p.clipr a0, a1, a2",
         [](const Operands& o) {
             // [-(rs2 + 1), rs2], the low bound checked first (GVSoC lib_CLIP)
             int64_t lo = -sx(o.b) - 1, hi = sx(o.b);
             return sx(o.a) < lo ? u(lo) : sx(o.a) > hi ? u(hi) : o.a;
         }},
        {rr(0b0001010, 6), "p.clipur a0, a1, a2",
         [](const Operands& o) { return sx(o.a) > sx(o.b) ? o.b
                                        : sx(o.a) <= 0    ? 0u
                                                          : o.a; }},
        {r1(0b0000010, 0), "p.abs a0, a1",
         [](const Operands& o) { return u(sx(o.a) < 0 ? -sx(o.a) : sx(o.a)); }},
        {rr(0b0000010, 4), "p.min a0, a1, a2",
         [](const Operands& o) { return sx(o.a) < sx(o.b) ? o.a : o.b; }},
        {rr(0b0000010, 5), "p.minu a0, a1, a2", [](const Operands& o) { return o.a < o.b ? o.a : o.b; }},
        {rr(0b0000010, 6), "p.max a0, a1, a2",
         [](const Operands& o) { return sx(o.a) > sx(o.b) ? o.a : o.b; }},
        {rr(0b0000010, 7), "p.maxu a0, a1, a2", [](const Operands& o) { return o.a > o.b ? o.a : o.b; }},
        {r1(0b0001000, 0), "p.ff1 a0, a1", [](const Operands& o) { return ref_ff1(o.a); }},
        {r1(0b0001000, 1), "p.fl1 a0, a1", [](const Operands& o) { return ref_fl1(o.a); }},
        {r1(0b0001000, 2), "p.clb a0, a1", [](const Operands& o) { return ref_clb(o.a); }},
        {r1(0b0001000, 3), "p.cnt a0, a1", [](const Operands& o) { return ref_cnt(o.a); }},
        {r1(0b0001000, 4), "p.exths a0, a1", [](const Operands& o) { return u(s16(o.a)); }},
        {r1(0b0001000, 5), "p.exthz a0, a1", [](const Operands& o) { return o.a & 0xFFFF; }},
        {r1(0b0001000, 6), "p.extbs a0, a1", [](const Operands& o) { return u(int8_t(uint8_t(o.a))); }},
        {r1(0b0001000, 7), "p.extbz a0, a1", [](const Operands& o) { return o.a & 0xFF; }},
        // Register bit fields: rs2[9:5] = size - 1, rs2[4:0] = offset.
        {rr(0b1000000, 0), "p.extractr a0, a1, a2",
         [](const Operands& o) { return ref_extract(o.a, (o.b >> 5) & 31, o.b & 31); }},
        {rr(0b1000000, 1), "p.extractur a0, a1, a2",
         [](const Operands& o) { return ref_extractu(o.a, (o.b >> 5) & 31, o.b & 31); }},
        {rr(0b1000000, 2), "p.insertr a0, a1, a2",
         [](const Operands& o) {
             uint32_t m = field_mask((o.b >> 5) & 31, o.b & 31);
             return (o.rd & ~m) | ((o.a << (o.b & 31)) & m);
         }},
        {rr(0b1000000, 3), "p.bclrr a0, a1, a2",
         [](const Operands& o) { return o.a & ~field_mask((o.b >> 5) & 31, o.b & 31); }},
        {rr(0b1000000, 4), "p.bsetr a0, a1, a2",
         [](const Operands& o) { return o.a | field_mask((o.b >> 5) & 31, o.b & 31); }},
    };
}

/// The immediate forms, one case per immediate value swept.
std::vector<Case> immediate_cases() {
    std::vector<Case> out;
    for (unsigned is2 = 0; is2 < 32; ++is2) {
        // Bounds 2^(Is2-1): Is2 = 0 clips as Is2 = 1 (GVSoC p_clipi_exec).
        int64_t half = int64_t(1) << (is2 ? is2 - 1 : 0);
        out.push_back({clip_imm(1, a0, a1, is2), fmt::format("p.clip a0, a1, {}", is2),
                       [half](const Operands& o) { return clamp(sx(o.a), -half, half - 1); }});
        out.push_back({clip_imm(2, a0, a1, is2), fmt::format("p.clipu a0, a1, {}", is2),
                       [half](const Operands& o) { return clamp(sx(o.a), 0, half - 1); }});
    }
    const unsigned sizes[] = {0, 1, 3, 7, 8, 15, 16, 30, 31};
    for (unsigned is3 : sizes) {
        for (unsigned is2 = 0; is2 < 32; is2 += (is3 % 2 ? 3 : 5)) {
            auto text = [&](const char* n) { return fmt::format("{} a0, a1, {}, {}", n, is3, is2); };
            out.push_back({bitfield(0, a0, a1, is3, is2), text("p.extract"),
                           [=](const Operands& o) { return ref_extract(o.a, is3, is2); }});
            out.push_back({bitfield(1, a0, a1, is3, is2), text("p.extractu"),
                           [=](const Operands& o) { return ref_extractu(o.a, is3, is2); }});
            out.push_back({bitfield(2, a0, a1, is3, is2), text("p.insert"), [=](const Operands& o) {
                               uint32_t m = field_mask(is3, is2);
                               return (o.rd & ~m) | ((o.a << is2) & m);
                           }});
            out.push_back({bitfield(3, a0, a1, is3, is2), text("p.bclr"),
                           [=](const Operands& o) { return o.a & ~field_mask(is3, is2); }});
            out.push_back({bitfield(4, a0, a1, is3, is2), text("p.bset"),
                           [=](const Operands& o) { return o.a | field_mask(is3, is2); }});
        }
    }
    for (unsigned is3 = 0; is3 < 32; ++is3) {
        auto text = [&](const char* n) { return fmt::format("{} a0, a1, a2, {}", n, is3); };
        // Arithmetic shifts of the wrapped 32-bit result (floor division by 2^Is3).
        out.push_back({norm(0b00, 2, a0, a1, a2, is3), text("p.addN"),
                       [=](const Operands& o) { return u(sx(o.a + o.b) >> is3); }});
        out.push_back({norm(0b10, 0, a0, a1, a2, is3), text("p.mulsN"),
                       [=](const Operands& o) { return u((s16(o.a) * s16(o.b)) >> is3); }});
        out.push_back({norm(0b10, 1, a0, a1, a2, is3), text("p.macsN"),
                       [=](const Operands& o) { return u(sx(o.rd + u(s16(o.a) * s16(o.b))) >> is3); }});
    }
    return out;
}

} // namespace

TEST_CASE("xpulp alu: register forms against host references", "[xpulp][isa]") {
    InsnRunner r;
    const auto ops = operand_set();
    for (const Case& c : register_cases()) {
        INFO(c.text);
        CHECK(sweep(r, c, ops) == "");
    }
}

TEST_CASE("xpulp alu: immediate forms for every immediate swept", "[xpulp][isa]") {
    InsnRunner r;
    const auto ops = small_operand_set();
    for (const Case& c : immediate_cases()) {
        INFO(c.text);
        CHECK(sweep(r, c, ops) == "");
    }
}

TEST_CASE("xpulp alu: the references agree with the documented corner values", "[xpulp][isa]") {
    CHECK(ref_ff1(0) == 32);
    CHECK(ref_fl1(0) == 32);
    CHECK(ref_fl1(1) == 0);
    CHECK(ref_clb(0) == 0);
    CHECK(ref_clb(0xFFFFFFFF) == 31);
    CHECK(ref_clb(1) == 30);
    CHECK(ref_clb(0x80000000) == 0);
    CHECK(ref_extract(0x00000080, 7, 0) == 0xFFFFFF80); // 8 bits from bit 0, sign-extended
    CHECK(ref_extractu(0xABCD1234, 7, 8) == 0x12);
    CHECK(field_mask(31, 16) == 0xFFFF0000); // cut at bit 31
}

TEST_CASE("xpulp alu: p.mac with rd = rs1 accumulates the old value", "[xpulp][isa]") {
    InsnRunner r;
    r.load(op_r(0b0100001, 0, a0, a0, a1)); // p.mac a0, a0, a1: a0 = a0 + a0 * a1
    REQUIRE(r.run({{a0, 3}, {a1, 5}}));
    CHECK(r.x(a0) == 3 + 3 * 5);
}

TEST_CASE("xpulp alu: every OP and custom-2 entry of the table is tested", "[xpulp][isa]") {
    std::vector<uint32_t> words;
    for (const Case& c : register_cases())
        words.push_back(c.word);
    for (const Case& c : immediate_cases())
        words.push_back(c.word);
    CHECK(uncovered(xpulp_insns(), kOp, words) == "");
    CHECK(uncovered(xpulp_insns(), kCustom2, words) == "");
}
