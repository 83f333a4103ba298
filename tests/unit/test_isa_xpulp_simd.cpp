// Xpulpv2 / Xgap8 packed SIMD (OP-V) on the simulator against host references that work on
// arrays of elements: every operation in its vector, .sc and .sci forms (every immediate),
// halfwords and bytes, on edge and fixed-seed random operands; plus a few golden vectors from
// the PULP riscv-tests (pv_sdotsp.S, pv_sdotusp.S, pv_sdotup.S, pv_dotusp.S, pv_shuffle2.S).
#include <catch2/catch.hpp>

#include <array>
#include <functional>

#include "sim/isa/isa_table.h"
#include "tests/support/encode_xpulp.h"
#include "tests/support/xpulp_sweep.h"

using namespace gap8;
using namespace gap8::test;
using namespace gap8::test::xp;

namespace {

/// A register as elements of `w` bits (lane 0 = the least significant), unsigned or signed.
struct Elems {
    int w, n;
    std::array<int64_t, 4> v{};
    Elems(uint32_t reg, int width, bool is_signed) : w(width), n(32 / width) {
        for (int i = 0; i < n; ++i) {
            uint64_t e = (reg >> (i * w)) & ((1u << w) - 1);
            v[i] = is_signed && (e >> (w - 1)) ? int64_t(e) - (int64_t(1) << w) : int64_t(e);
        }
    }
};
uint32_t join(const std::array<int64_t, 4>& e, int w) {
    uint32_t out = 0;
    for (int i = 0; i < 32 / w; ++i)
        out |= uint32_t(uint64_t(e[i]) & ((1u << w) - 1)) << (i * w);
    return out;
}
int64_t as_signed(int64_t v, int w) {
    uint64_t m = (uint64_t(1) << w) - 1, e = uint64_t(v) & m;
    return (e >> (w - 1)) ? int64_t(e) - (int64_t(1) << w) : int64_t(e);
}

enum class Form { Vec, Sc, Sci };
const char* form_suffix(Form f) { return f == Form::Vec ? "" : f == Form::Sc ? ".sc" : ".sci"; }
uint32_t funct3_of(Form f, int w) { return (f == Form::Vec ? 0 : f == Form::Sc ? 4 : 6) + (w == 8 ? 1 : 0); }

/// The second operand's element i: rs2's element i (vector), rs2's element 0 (.sc) or the immediate.
int64_t second(const Elems& b, Form f, int i, int64_t imm, bool is_signed) {
    if (f == Form::Vec) return b.v[i];
    if (f == Form::Sc) return b.v[0];
    return is_signed ? as_signed(imm, b.w) : int64_t(uint64_t(imm) & ((1u << b.w) - 1));
}

struct LaneOp {
    const char* name;
    uint32_t funct6;
    bool is_signed; ///< elements (and the .sci immediate) are signed
    std::function<int64_t(int64_t x, int64_t y, int w)> f;
};
int64_t amount(int64_t y, int w) { return int64_t(uint64_t(y) & uint64_t(w - 1)); }
const LaneOp kLaneOps[] = {
    {"add", 0b000000, true, [](int64_t x, int64_t y, int) { return x + y; }},
    {"sub", 0b000010, true, [](int64_t x, int64_t y, int) { return x - y; }},
    // The element sum wraps to w bits, then halves rounding down (GVSoC VEC_EXPR AVG).
    {"avg", 0b000100, true, [](int64_t x, int64_t y, int w) { return as_signed(x + y, w) >> 1; }},
    {"min", 0b001000, true, [](int64_t x, int64_t y, int) { return std::min(x, y); }},
    {"minu", 0b001010, false, [](int64_t x, int64_t y, int) { return std::min(x, y); }},
    {"max", 0b001100, true, [](int64_t x, int64_t y, int) { return std::max(x, y); }},
    {"maxu", 0b001110, false, [](int64_t x, int64_t y, int) { return std::max(x, y); }},
    {"srl", 0b010000, false, [](int64_t x, int64_t y, int w) { return x >> amount(y, w); }},
    {"sra", 0b010010, true, [](int64_t x, int64_t y, int w) { return x >> amount(y, w); }},
    {"sll", 0b010100, false, [](int64_t x, int64_t y, int w) { return x << amount(y, w); }},
};

struct DotOp {
    const char* name;
    uint32_t funct6;
    bool signed_a, signed_b, accumulate;
};
const DotOp kDotOps[] = {
    {"dotup", 0b100000, false, false, false}, {"dotusp", 0b100010, false, true, false},
    {"dotsp", 0b100110, true, true, false},   {"sdotup", 0b101000, false, false, true},
    {"sdotusp", 0b101010, false, true, true}, {"sdotsp", 0b101110, true, true, true},
};

std::string name_of(const char* op, Form f, int w) {
    return fmt::format("pv.{}{}.{}", op, form_suffix(f), w == 16 ? 'h' : 'b');
}
/// The encoding and disassembly of one form (imm used by .sci only).
std::pair<uint32_t, std::string> encode(const char* op, uint32_t funct6, Form f, int w, int64_t imm) {
    std::string n = name_of(op, f, w);
    if (f == Form::Sci)
        return {pv_sci(funct6, funct3_of(f, w), a0, a1, int32_t(imm)), fmt::format("{} a0, a1, {}", n, imm)};
    return {pv_rr(funct6, funct3_of(f, w), a0, a1, a2), n + " a0, a1, a2"};
}

/// Every form of every lane operation and dot product; .sci once per immediate value.
std::vector<std::pair<Case, bool>> arithmetic_cases() {
    std::vector<std::pair<Case, bool>> out; // (case, is a .sci case)
    for (int w : {16, 8}) {
        for (Form f : {Form::Vec, Form::Sc, Form::Sci}) {
            for (int k = 0; k < (f == Form::Sci ? 64 : 1); ++k) {
                for (const LaneOp& op : kLaneOps) {
                    int64_t imm = op.is_signed ? (k >= 32 ? k - 64 : k) : k;
                    auto [word, text] = encode(op.name, op.funct6, f, w, imm);
                    Reference ref = [&op, f, w, imm](const Operands& o) {
                        Elems a(o.a, w, op.is_signed), b(o.b, w, op.is_signed);
                        std::array<int64_t, 4> r{};
                        for (int i = 0; i < a.n; ++i)
                            r[i] = op.f(a.v[i], second(b, f, i, imm, op.is_signed), w);
                        return join(r, w);
                    };
                    out.push_back({{word, text, ref}, f == Form::Sci});
                }
                for (const DotOp& op : kDotOps) {
                    int64_t imm = op.signed_b ? (k >= 32 ? k - 64 : k) : k;
                    auto [word, text] = encode(op.name, op.funct6, f, w, imm);
                    Reference ref = [&op, f, w, imm](const Operands& o) {
                        Elems a(o.a, w, op.signed_a), b(o.b, w, op.signed_b);
                        int64_t sum = op.accumulate ? int64_t(o.rd) : 0;
                        for (int i = 0; i < a.n; ++i)
                            sum += a.v[i] * second(b, f, i, imm, op.signed_b);
                        return uint32_t(uint64_t(sum));
                    };
                    out.push_back({{word, text, ref}, f == Form::Sci});
                }
            }
        }
    }
    return out;
}

/// abs, element extract/insert, shuffle2 and the packing instructions.
std::vector<std::pair<Case, bool>> other_cases() {
    std::vector<std::pair<Case, bool>> out;
    for (int w : {16, 8}) {
        char sfx = w == 16 ? 'h' : 'b';
        uint32_t f3 = w == 16 ? kH : kB, sci = w == 16 ? kSciH : kSciB;
        out.push_back({{pv_rr(0b011100, f3, a0, a1, 0), fmt::format("pv.abs.{} a0, a1", sfx),
                        [w](const Operands& o) {
                            Elems a(o.a, w, true);
                            for (int i = 0; i < a.n; ++i)
                                a.v[i] = a.v[i] < 0 ? -a.v[i] : a.v[i]; // -128 wraps back to 0x80
                            return join(a.v, w);
                        }},
                       false});
        // pv.shuffle2: selector element i, bit log2(n) picks rs1 (1) or rd (0), the low bits the element.
        out.push_back({{pv_rr(0b110010, f3, a0, a1, a2), fmt::format("pv.shuffle2.{} a0, a1, a2", sfx),
                        [w](const Operands& o) {
                            Elems a(o.a, w, false), sel(o.b, w, false), d(o.rd, w, false);
                            std::array<int64_t, 4> r{};
                            for (int i = 0; i < a.n; ++i) {
                                int64_t s = sel.v[i];
                                r[i] = (s & a.n) ? a.v[s % a.n] : d.v[s % a.n];
                            }
                            return join(r, w);
                        }},
                       false});
        // Element index: the immediate modulo the element count (RI5CY uses its low bits).
        for (int imm = 0; imm < 64; ++imm) {
            int idx = imm % (32 / w);
            out.push_back(
                {{pv_sci(0b011110, sci, a0, a1, imm), fmt::format("pv.extract.{} a0, a1, {}", sfx, imm),
                  [w, idx](const Operands& o) { return uint32_t(Elems(o.a, w, true).v[idx]); }},
                 true});
            out.push_back(
                {{pv_sci(0b100100, sci, a0, a1, imm), fmt::format("pv.extractu.{} a0, a1, {}", sfx, imm),
                  [w, idx](const Operands& o) { return uint32_t(Elems(o.a, w, false).v[idx]); }},
                 true});
            out.push_back(
                {{pv_sci(0b101100, sci, a0, a1, imm), fmt::format("pv.insert.{} a0, a1, {}", sfx, imm),
                  [w, idx](const Operands& o) {
                      Elems d(o.rd, w, false);
                      d.v[idx] = Elems(o.a, w, false).v[0];
                      return join(d.v, w);
                  }},
                 true});
        }
    }
    auto h0 = [](uint32_t v) { return v & 0xFFFF; };
    auto h1 = [](uint32_t v) { return v >> 16; };
    auto b0 = [](uint32_t v) { return v & 0xFF; };
    out.push_back({{pv_rr(0b110100, kH, a0, a1, a2), "pv.pack.h a0, a1, a2",
                    [=](const Operands& o) { return h0(o.a) << 16 | h0(o.b); }},
                   false});
    out.push_back({{pv_rr(0b110110, kB, a0, a1, a2), "pv.packhi.b a0, a1, a2",
                    [=](const Operands& o) { return b0(o.a) << 24 | b0(o.b) << 16 | h0(o.rd); }},
                   false});
    out.push_back({{pv_rr(0b111000, kB, a0, a1, a2), "pv.packlo.b a0, a1, a2",
                    [=](const Operands& o) { return h1(o.rd) << 16 | b0(o.a) << 8 | b0(o.b); }},
                   false});
    // Xgap8: bit 25 is not decoded, so both values of it are the same instruction.
    for (uint32_t bit25 : {0u, 1u << 25}) {
        out.push_back({{pv_rr(0b110100, kSciH, a0, a1, a2) | bit25, "pv.pack.h.h a0, a1, a2",
                        [=](const Operands& o) { return h1(o.a) << 16 | h1(o.b); }},
                       false});
        out.push_back({{pv_rr(0b110100, kScH, a0, a1, a2) | bit25, "pv.pack.h.l a0, a1, a2",
                        [=](const Operands& o) { return h0(o.a) << 16 | h0(o.b); }},
                       false});
    }
    return out;
}

void run_all(const std::vector<std::pair<Case, bool>>& cases) {
    InsnRunner r;
    const auto ops = operand_set(), few = small_operand_set();
    for (const auto& [c, is_sci] : cases) {
        INFO(c.text);
        CHECK(sweep(r, c, is_sci ? few : ops) == "");
    }
}

} // namespace

TEST_CASE("xpulp simd: lane operations and dot products in every form", "[xpulp][isa]") {
    run_all(arithmetic_cases());
}

TEST_CASE("xpulp simd: abs, extract, insert, shuffle2 and packing", "[xpulp][isa]") {
    run_all(other_cases());
}

TEST_CASE("xpulp simd: golden vectors from the PULP riscv-tests", "[xpulp][isa]") {
    struct Golden {
        uint32_t word, rd, rs1, rs2, want;
    };
    const Golden kGolden[] = {
        {pv_rr(0b101110, kH, a0, a1, a2), 0x856509B6, 0xFE67FB1A, 0x50E4DE57, 0x8588AF48}, // pv.sdotsp.h
        {pv_rr(0b101010, kH, a0, a1, a2), 0x856509B6, 0xFE67FB1A, 0x50E4DE57, 0xB4C3AF48}, // pv.sdotusp.h
        {pv_rr(0b101000, kH, a0, a1, a2), 0x856509B6, 0xFE67FB1A, 0x50E4DE57, 0xAFDDAF48}, // pv.sdotup.h
        {pv_rr(0b100010, kH, a0, a1, a2), 0, 0xFE67FB1A, 0x50E4DE57, 0x2F5EA592},          // pv.dotusp.h
        {pv_rr(0b100010, kH, a0, a1, a2), 0, 0xADBC1E09, 0xA2C806FA, 0xC18E3DAA},          // pv.dotusp.h
        {pv_rr(0b100000, kH, a0, a1, a2), 0, 0xFE67FB1A, 0x50E4DE57, 0x2A78A592},          // pv.dotup.h
        {pv_rr(0b110010, kH, a0, a1, a2), 0xF0C3A85B, 0xABD03F6E, 0x1D4B26D0, 0xABD0A85B}, // pv.shuffle2.h
    };
    InsnRunner r;
    for (const Golden& g : kGolden) {
        INFO(disassemble(g.word, 0));
        r.load(g.word);
        REQUIRE(r.run({{a0, g.rd}, {a1, g.rs1}, {a2, g.rs2}}));
        CHECK(r.x(a0) == g.want);
    }
}

TEST_CASE("xpulp simd: sdot and insert read rd, so that the load-use rule sees it", "[xpulp][isa]") {
    for (uint32_t word : {pv_rr(0b101110, kB, a0, a1, a2), pv_sci(0b101110, kSciB, a0, a1, -1),
                          pv_sci(0b101100, kSciB, a0, a1, 2), pv_rr(0b110010, kB, a0, a1, a2),
                          pv_rr(0b110110, kB, a0, a1, a2), pv_rr(0b111000, kB, a0, a1, a2)}) {
        INFO(disassemble(word, 0));
        CHECK((decode(word).reads & (1u << a0)) != 0);
    }
    for (uint32_t word : {pv_rr(0b100110, kB, a0, a1, a2), pv_sci(0b000000, kSciB, a0, a1, 3),
                          pv_rr(0b110100, kH, a0, a1, a2)}) {
        INFO(disassemble(word, 0));
        CHECK((decode(word).reads & (1u << a0)) == 0);
    }
    // A .sci immediate is not a register read.
    CHECK(decode(pv_sci(0b000000, kSciB, a0, a1, 2 << 1)).reads == 1u << a1);
}

TEST_CASE("xpulp simd: every OP-V entry of the table is tested", "[xpulp][isa]") {
    std::vector<uint32_t> words;
    for (const auto& [c, sci] : arithmetic_cases())
        words.push_back(c.word);
    for (const auto& [c, sci] : other_cases())
        words.push_back(c.word);
    CHECK(uncovered(xpulp_insns(), kOpV, words) == "");
}
