// The instruction table checked against itself, the decoder and the disassembler:
// encodings only overlap where one nests inside the other, every entry decodes
// back to itself (or to a more specific entry), the disassembler prints what the
// table says, and reserved encodings are illegal when decoded and when executed.
#include <catch2/catch.hpp>

#include <bit>
#include <fmt/format.h>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "sim/isa/decoder.h"
#include "sim/isa/disasm.h"
#include "sim/isa/exec_rv32i.h"
#include "sim/isa/isa_table.h"
#include "tests/support/encode.h"
#include "tests/support/test_machine.h"

using namespace gap8;
using namespace gap8::test;

namespace {

/// Pairs of same-length entries that can match one word without one mask strictly containing the other.
std::string overlap_violations(std::span<const InsnSpec> table) {
    std::string out;
    for (size_t i = 0; i < table.size(); ++i) {
        for (size_t j = i + 1; j < table.size(); ++j) {
            const InsnSpec &a = table[i], &b = table[j];
            if (a.compressed() != b.compressed()) continue;
            if (((a.match ^ b.match) & a.mask & b.mask) != 0) continue; // disjoint
            uint32_t common = a.mask & b.mask;
            bool nested = a.mask != b.mask && (common == a.mask || common == b.mask);
            if (!nested)
                out += fmt::format("{} (0x{:08x}/0x{:08x}) overlaps {} (0x{:08x}/0x{:08x}); ", a.name,
                                   a.match, a.mask, b.name, b.match, b.mask);
        }
    }
    return out;
}

/// The most specific entry matching `bits` (by mask popcount), or nullptr.
const InsnSpec* most_specific(uint32_t bits) {
    bool compressed = (bits & 3) != 3;
    if (compressed) bits &= 0xFFFF;
    const InsnSpec* best = nullptr;
    for (const InsnSpec& s : isa_table())
        if (s.compressed() == compressed && s.matches(bits) &&
            (!best || std::popcount(s.mask) > std::popcount(best->mask)))
            best = &s;
    return best;
}

uint32_t random_word(const InsnSpec& s, std::mt19937& rng) {
    uint32_t w = (rng() & ~s.mask) | s.match;
    return s.compressed() ? w & 0xFFFF : w;
}

// Register fields straight from the RISC-V encodings (unprivileged spec, chapters 2 and 16),
// in the order the disassembler prints them.
constexpr const char* kAbi[32] = {"zero", "ra", "sp", "gp", "tp",  "t0",  "t1", "t2", "s0", "s1", "a0",
                                  "a1",   "a2", "a3", "a4", "a5",  "a6",  "a7", "s2", "s3", "s4", "s5",
                                  "s6",   "s7", "s8", "s9", "s10", "s11", "t3", "t4", "t5", "t6"};

std::vector<std::string> expected_regs(const InsnSpec& s, uint32_t w) {
    auto f = [&](int hi, int lo) { return (w >> lo) & ((1u << (hi - lo + 1)) - 1); };
    uint32_t rd = f(11, 7), rs1 = f(19, 15), rs2 = f(24, 20);
    switch (s.fmt) {
    case Fmt::CAddi4spn: rd = 8 + f(4, 2), rs1 = 2; break;
    case Fmt::CLw: rd = 8 + f(4, 2), rs1 = 8 + f(9, 7); break;
    case Fmt::CSw: rs2 = 8 + f(4, 2), rs1 = 8 + f(9, 7); break;
    case Fmt::CAddi16sp: rd = 2; break;
    case Fmt::CShift:
    case Fmt::CAndi: rd = 8 + f(9, 7); break;
    case Fmt::CArith: rd = 8 + f(9, 7), rs2 = 8 + f(4, 2); break;
    case Fmt::CBranch: rs1 = 8 + f(9, 7); break;
    case Fmt::CLwsp: rs1 = 2; break;
    case Fmt::CJr:
    case Fmt::CJalr: rs1 = f(11, 7); break;
    case Fmt::CMv:
    case Fmt::CAdd: rs2 = f(6, 2); break;
    case Fmt::CSwsp: rs2 = f(6, 2), rs1 = 2; break;
    default: break; // 32-bit formats, and CI forms whose rd is bits 11:7
    }
    auto names = [&](std::initializer_list<uint32_t> r) {
        std::vector<std::string> v;
        for (uint32_t i : r)
            v.push_back(kAbi[i]);
        return v;
    };
    switch (s.print) {
    case Print::RdRs1Rs2: return names({rd, rs1, rs2});
    case Print::RdRs1Imm:
    case Print::RdImmRs1:
    case Print::RdCsrRs1: return names({rd, rs1});
    case Print::Rs2ImmRs1: return names({rs2, rs1});
    case Print::Rs1Rs2Target: return names({rs1, rs2});
    case Print::RdUpper:
    case Print::RdTarget:
    case Print::RdCsrZimm:
    case Print::RdImm: return names({rd});
    case Print::RdRs2: return names({rd, rs2});
    case Print::Rs1Target:
    case Print::Rs1: return names({rs1});
    case Print::None:
    case Print::Target: return {};
    // Xpulpv2: rs3 of the register-offset stores is bits 11:7 (the rd field).
    case Print::RdRs1:
    case Print::RdImmRs1Inc:
    case Print::RdRs1SizeOff: return names({rd, rs1});
    case Print::RdRs2Rs1Inc:
    case Print::RdRs2Rs1: return names({rd, rs2, rs1});
    case Print::Rs2ImmRs1Inc: return names({rs2, rs1});
    case Print::Rs2Rs3Rs1Inc:
    case Print::Rs2Rs3Rs1: return names({rs2, rd, rs1});
    case Print::RdRs1Rs2Imm: return names({rd, rs1, rs2});
    case Print::Rs1ImmTarget:
    case Print::LoopRs1:
    case Print::LoopRs1Target: return names({rs1});
    case Print::LoopTarget:
    case Print::LoopImm:
    case Print::LoopImmTarget: return {}; // the loop index prints as x0 / x1
    }
    return {};
}

/// The register names in a disassembly, in order.
std::vector<std::string> printed_regs(const std::string& text) {
    std::set<std::string> abi(std::begin(kAbi), std::end(kAbi));
    std::vector<std::string> out;
    std::string token;
    for (char c : text + " ") {
        if (c == ' ' || c == ',' || c == '(' || c == ')' || c == '!') {
            if (abi.count(token)) out.push_back(token);
            token.clear();
        } else {
            token += c;
        }
    }
    return out;
}

} // namespace

TEST_CASE("table: the overlap check finds a non-nested pair", "[isa]") {
    const InsnSpec bad[] = {
        {"a", 0x0013, 0x707F, Fmt::I, Print::None, nullptr, TimingClass::Alu},
        {"b", 0x0013, 0x00FF, Fmt::I, Print::None, nullptr, TimingClass::Alu}, // neither contains the other
        {"c", 0x0013, 0x707F, Fmt::I, Print::None, nullptr, TimingClass::Alu}, // same mask as a
        {"d", 0x0033, 0x707F, Fmt::I, Print::None, nullptr, TimingClass::Alu}, // disjoint from all
    };
    std::string v = overlap_violations(bad);
    CHECK_THAT(v, Catch::Contains("a (") && Catch::Contains("overlaps b") && Catch::Contains("overlaps c"));
    CHECK_THAT(v, !Catch::Contains("overlaps d"));
}

TEST_CASE("table: encodings overlap only by nesting", "[isa]") {
    CHECK(overlap_violations(isa_table()) == "");
}

TEST_CASE("table: entries are well formed and named uniquely", "[isa]") {
    // Unique by mnemonic and operand syntax: the three p.lw forms differ in their operands, as in assembly.
    std::set<std::pair<std::string_view, Print>> names;
    for (const InsnSpec& s : isa_table()) {
        INFO(s.name);
        CHECK((s.match & ~s.mask) == 0);
        CHECK((s.mask & 3) == 3); // the length bits are always decided
        if (s.compressed())
            CHECK(s.mask <= 0xFFFF);
        else
            CHECK((s.mask & 0x7F) == 0x7F); // the whole major opcode
        CHECK(s.exec != nullptr);
        CHECK(names.insert({s.name, s.print}).second);
        CHECK(s.compressed() == s.name.starts_with("c."));
    }
    CHECK(names.size() == isa_table().size());
    CHECK(names.count({"c.jr", Print::Rs1}) == 1);
}

TEST_CASE("table: every entry decodes back to itself or to a more specific entry", "[isa]") {
    std::mt19937 rng(1234);
    for (const InsnSpec& s : isa_table()) {
        std::string bad;
        int hits = 0;
        for (int k = 0; k < 200; ++k) {
            uint32_t w = k == 0 ? s.match : random_word(s, rng);
            Decoded d = decode(w);
            const InsnSpec* got = spec_of(d);
            const InsnSpec* want = most_specific(w); // s itself or an entry nested inside it
            auto fail = [&](const char* what) { bad += fmt::format("0x{:08x}: {}; ", w, what); };
            if (!want || (want->mask & s.mask) != s.mask)
                fail("no entry, or a non-nested one, matches");
            else if (got && got != want)
                fail("decoded to a less specific entry");
            else if (got && (d.exec != got->exec || d.length != (s.compressed() ? 2 : 4)))
                fail("exec or length");
            else if (!got && (want->constraints == kNoConstraint || d.exec != &exec::illegal))
                fail("illegal without a reserved operand value");
            hits += got == &s;
        }
        INFO(s.name);
        CHECK(bad == "");
        CHECK(hits > 0); // no entry is shadowed completely
    }
}

TEST_CASE("disasm: random words print the entry's name and registers", "[isa]") {
    std::mt19937 rng(99);
    for (const InsnSpec& s : isa_table()) {
        std::string bad;
        int checked = 0;
        for (int k = 0; k < 100; ++k) {
            uint32_t w = random_word(s, rng);
            if (spec_of(decode(w)) != &s) continue;
            std::string text = disassemble(w, 0x1C000000);
            bool named =
                text.starts_with(s.name) && (text.size() == s.name.size() || text[s.name.size()] == ' ');
            if (!named || printed_regs(text) != expected_regs(s, w))
                bad += fmt::format("0x{:08x} -> \"{}\"; ", w, text);
            ++checked;
        }
        INFO(s.name);
        CHECK(bad == "");
        CHECK(checked > 0);
    }
}

TEST_CASE("disasm: exact strings", "[isa]") {
    const uint32_t pc = 0x1C000000;
    CHECK(disassemble(addi(10, 10, 1), pc) == "addi a0, a0, 1");
    CHECK(disassemble(lw(15, 8, -4), pc) == "lw a5, -4(s0)");
    CHECK(disassemble(sw(1, 2, 12), pc) == "sw ra, 12(sp)");
    CHECK(disassemble(beq(10, 11, 16), pc) == "beq a0, a1, 0x1c000010");
    CHECK(disassemble(bne(10, 0, -8), pc + 8) == "bne a0, zero, 0x1c000000");
    CHECK(disassemble(jal(1, 0x100), pc) == "jal ra, 0x1c000100");
    CHECK(disassemble(jalr(0, 1, 0), pc) == "jalr zero, 0(ra)");
    CHECK(disassemble(lui(10, 0x12345), pc) == "lui a0, 0x12345");
    CHECK(disassemble(srai(31, 30, 31), pc) == "srai t6, t5, 31");
    CHECK(disassemble(csrrs(10, 0xB00, 0), pc) == "csrrs a0, mcycle, zero");
    CHECK(disassemble(csrrw(0, 0x305, 5), pc) == "csrrw zero, mtvec, t0");
    CHECK(disassemble(csrrsi(0, 0x300, 8), pc) == "csrrsi zero, mstatus, 8");
    CHECK(disassemble(csrrs(11, 0x781, 0), pc) == "csrrs a1, pccr1, zero");
    CHECK(disassemble(kEcall, pc) == "ecall");
    CHECK(disassemble(kMret, pc) == "mret");
    CHECK(disassemble(0x4522, pc) == "c.lwsp a0, 8(sp)");
    CHECK(disassemble(0x8082, pc) == "c.jr ra");
    CHECK(disassemble(0x557D, pc) == "c.li a0, -1");        // 010 1 01010 11111 01
    CHECK(disassemble(0x7139, pc) == "c.addi16sp sp, -64"); // 011 1 00010 01110 01
    CHECK(disassemble(0xBFF5, pc + 4) == "c.j 0x1c000000"); // c.j -4
    CHECK(disassemble(0x0001, pc) == "c.nop");
    CHECK(disassemble(0x9002, pc) == "c.ebreak");
    CHECK(disassemble(0xDEAD0001, pc) == "c.nop"); // a compressed word ignores the upper half
}

namespace {

struct IllegalCase {
    uint32_t bits;
    const char* why;
};

// Reserved or unsupported encodings (RISC-V unprivileged spec 20191213, chapter 16 and 2.4).
constexpr IllegalCase kIllegal[] = {
    {0x00000000, "all zero: c.addi4spn with nzuimm 0"},
    {0xFFFFFFFF, "all ones"},
    {0x0004, "c.addi4spn s1, sp, 0: nzuimm = 0 is reserved"},
    {0x4002, "c.lwsp with rd = 0 is reserved"},
    {0x4012, "c.lwsp x0, 4(sp)"},
    {0x8002, "c.jr with rs1 = 0 is reserved"},
    {0x6101, "c.addi16sp with nzimm = 0 is reserved"},
    {0x6081, "c.lui ra, 0: nzimm = 0 is reserved"},
    {0x9C01, "c.subw: RV64 only"},
    {0x9C21, "c.addw: RV64 only"},
    {0x9001, "c.srli with shamt[5] = 1: reserved on RV32C"},
    {0x9401, "c.srai with shamt[5] = 1: reserved on RV32C"},
    {0x1086, "c.slli ra with shamt[5] = 1: reserved on RV32C"},
    {0x2000, "c.fld: no D extension"},
    {0x6000, "c.flw: no F extension"},
    {0x8000, "quadrant 0 funct3 100 is reserved"},
    {0xE002, "c.fswsp: no F extension"},
    {slli(1, 1, 0) | 1u << 25, "slli with shamt[5] = 1: reserved on RV32"},
    {0x00004073, "SYSTEM funct3 100"},
    {0x0000007F, "opcode 1111111 (an 80+ bit encoding)"},
    {0x00002007, "flw: no F extension"},
    {0x00000033 | 3u << 25, "add with a funct7 of 0000011 (0000010 is Xpulpv2's p.abs/p.min)"},
};

} // namespace

TEST_CASE("illegal: reserved encodings decode and disassemble as illegal", "[isa]") {
    for (const IllegalCase& c : kIllegal) {
        INFO(c.why);
        Decoded d = decode(c.bits);
        CHECK(spec_of(d) == nullptr);
        CHECK(d.exec == &exec::illegal);
        bool compressed = (c.bits & 3) != 3;
        std::string want = compressed ? fmt::format("<illegal 0x{:04x}>", c.bits & 0xFFFF)
                                      : fmt::format("<illegal 0x{:08x}>", c.bits);
        CHECK(disassemble(c.bits, 0x1C000000) == want);
    }
}

TEST_CASE("illegal: reserved encodings trap with cause 2 and the bits in mtval", "[isa]") {
    for (const IllegalCase& c : kIllegal) {
        INFO(c.why);
        bool compressed = (c.bits & 3) != 3;
        uint32_t bits = compressed ? c.bits & 0xFFFF : c.bits;
        const uint32_t handler = TestMachine::kCodeBase + 0x100;
        TestMachine m;
        m.load_words({csrr(10, 0x342), csrr(11, 0x343), csrr(12, 0x341), jal(0, 0)}, handler);
        // csrw mtvec, t0; then the illegal instruction; the padding after it is a c.nop / nop.
        m.load_words({csrw(0x305, 5), compressed ? (bits | 0x00010000) : bits, kNop});
        m.x(5) = handler;
        m.run(500);
        CHECK_FALSE(m.fault());
        CHECK(m.hart().pc == handler + 12); // parked in the handler's final loop
        CHECK(m.x(10) == 2);
        CHECK(m.x(11) == bits);
        CHECK(m.x(12) == TestMachine::kCodeBase + 4);
    }
}

TEST_CASE("illegal: without mtvec an illegal instruction stops the core with a fault", "[isa]") {
    TestMachine m;
    m.load_words({kNop, 0x00004073, kEbreak});
    m.run();
    REQUIRE(m.fault());
    CHECK(m.fault()->cause == TrapCause::IllegalInstruction);
    CHECK(m.fault()->pc == TestMachine::kCodeBase + 4);
    CHECK(m.fault()->tval == 0x00004073);
    CHECK(m.fault()->insn_bits == 0x00004073);
    CHECK(m.fault()->insn_valid);
}
