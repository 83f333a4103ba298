#pragma once
// Shared pieces of the Xpulpv2 per-instruction tests: operand sets (edge values and a fixed-seed
// random set), and a sweep that runs one instruction on the simulator over them and compares rd
// with a host reference.
#include <fmt/format.h>
#include <functional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "sim/isa/decoder.h"
#include "sim/isa/disasm.h"
#include "tests/support/insn_runner.h"

namespace gap8::test::xp {

constexpr uint32_t a0 = 10, a1 = 11, a2 = 12, a3 = 13;

/// Edge operands: 0, ±1, the extremes of each element width, and mixed lanes.
inline const std::vector<uint32_t>& edge_values() {
    static const std::vector<uint32_t> v = {
        0,      1,      2,      0xFFFFFFFF, 0x80000000, 0x7FFFFFFF, 0x80,       0x7F,       0xFF,
        0x8000, 0x7FFF, 0xFFFF, 0x80808080, 0x7F7F7F7F, 0xFFFF8000, 0x00018001, 0x12345678, 0xDEADBEEF};
    return v;
}

struct Operands {
    uint32_t rd, a, b; ///< rd's value before, rs1, rs2
};

/// Every pair of edge values (rd cycling through them too), then `random` pairs from a fixed seed.
inline std::vector<Operands> operand_set(int random = 200, uint32_t seed = 2024) {
    std::vector<Operands> out;
    const auto& e = edge_values();
    size_t k = 0;
    for (uint32_t a : e)
        for (uint32_t b : e)
            out.push_back({e[k++ % e.size()] ^ 0x5A5A5A5A, a, b});
    std::mt19937 rng(seed);
    for (int i = 0; i < random; ++i) {
        uint32_t a = rng(), b = rng(), rd = rng();
        out.push_back({rd, a, b});
    }
    return out;
}

/// A smaller set for the immediate sweeps (each immediate value is its own encoding).
inline std::vector<Operands> small_operand_set() {
    std::vector<Operands> out;
    const auto& e = edge_values();
    for (size_t i = 0; i < e.size(); ++i)
        out.push_back({e[(i + 5) % e.size()], e[i], e[(i + 3) % e.size()]});
    std::mt19937 rng(77);
    for (int i = 0; i < 12; ++i)
        out.push_back({uint32_t(rng()), uint32_t(rng()), uint32_t(rng())});
    return out;
}

using Reference = std::function<uint32_t(const Operands&)>;

/// One instruction word (rd = a0, rs1 = a1, rs2 = a2), how it disassembles, and its reference.
struct Case {
    uint32_t word;
    std::string text; ///< the expected disassembly
    Reference ref;
};

/// Runs `c` on every operand triple; returns the first mismatches (empty if none), including a
/// wrong disassembly.
inline std::string sweep(InsnRunner& r, const Case& c, const std::vector<Operands>& ops) {
    std::string bad;
    std::string text = disassemble(c.word, InsnRunner::kCode);
    if (text != c.text)
        bad += fmt::format("0x{:08x} disassembles as \"{}\", want \"{}\"; ", c.word, text, c.text);
    r.load(c.word);
    int n = 0;
    for (const Operands& o : ops) {
        if (!r.run({{a0, o.rd}, {a1, o.a}, {a2, o.b}})) {
            bad += fmt::format("{}: did not reach the ebreak; ", c.text);
            break;
        }
        uint32_t want = c.ref(o), got = r.x(a0);
        if (got != want && n++ < 4)
            bad += fmt::format("{} (rd 0x{:x}, rs1 0x{:x}, rs2 0x{:x}) = 0x{:x}, want 0x{:x}; ", c.text, o.rd,
                               o.a, o.b, got, want);
    }
    return bad;
}

/// The table entries of `opcode` that no case decodes to (each file covers its opcodes).
inline std::string uncovered(std::span<const InsnSpec> entries, uint32_t opcode,
                             const std::vector<uint32_t>& words) {
    std::string out;
    for (const InsnSpec& s : entries) {
        if ((s.match & 0x7F) != opcode) continue;
        bool hit = false;
        for (uint32_t w : words) {
            const InsnSpec* got = spec_of(decode(w));
            hit = hit || (got && got->match == s.match && got->mask == s.mask);
        }
        if (!hit) out += fmt::format("{} (0x{:08x}); ", s.name, s.match);
    }
    return out;
}

} // namespace gap8::test::xp
