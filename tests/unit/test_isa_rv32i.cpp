// Every RV32I instruction executed on the simulator (set registers, the
// instruction, ebreak) and compared with a host reference on edge and random
// operands; control flow, loads and stores checked byte by byte.
#include <catch2/catch.hpp>

#include <cstring>
#include <fmt/format.h>
#include <random>
#include <string>
#include <vector>

#include "sim/isa/decoder.h"
#include "tests/support/encode.h"
#include "tests/support/test_machine.h"

using namespace gap8;
using namespace gap8::test;

namespace {

constexpr uint32_t kBase = TestMachine::kCodeBase;
constexpr uint32_t kSentinel = 0xDEADBEEF;

std::vector<uint32_t> operands() {
    std::vector<uint32_t> v = {0,          1,  2,  0xFFFFFFFF, 0x80000000, 0x7FFFFFFF, 0x80000001,
                               0xFFFFFFFE, 31, 32, 33,         0x55555555, 0xAAAAAAAA, 0x00000FFF};
    std::mt19937 rng(2024);
    for (int i = 0; i < 10; ++i)
        v.push_back(rng());
    return v;
}

/// Re-runs the loaded program from the code base with x11 = a, x12 = b; returns x10.
uint32_t rerun(TestMachine& m, uint32_t a, uint32_t b, uint32_t start = kBase) {
    m.soc().fc().reset(start);
    m.x(10) = kSentinel, m.x(11) = a, m.x(12) = b;
    m.run(10'000);
    REQUIRE(m.ended_on_ebreak());
    return m.x(10);
}

/// Collects the first few mismatches of a sweep into one readable string.
struct Mismatches {
    std::string text;
    int count = 0;
    void check(bool ok, const std::string& what) {
        if (!ok && count++ < 6) text += what + "; ";
    }
};

using Enc3 = uint32_t (*)(uint32_t, uint32_t, uint32_t);
using EncImm = uint32_t (*)(uint32_t, uint32_t, int32_t);
int32_t s32(uint32_t v) { return static_cast<int32_t>(v); }
/// Arithmetic shift right built from a logical one: the vacated top bits copy the sign.
uint32_t sra_ref(uint32_t a, uint32_t sh) {
    return sh == 0 ? a : (a >> sh) | ((a >> 31) ? ~0u << (32 - sh) : 0);
}

struct RCase {
    const char* name;
    Enc3 enc;
    uint32_t (*ref)(uint32_t, uint32_t);
};
const RCase kRegOps[] = {
    {"add", add, [](uint32_t a, uint32_t b) { return a + b; }},
    {"sub", sub, [](uint32_t a, uint32_t b) { return a - b; }},
    {"sll", sll, [](uint32_t a, uint32_t b) { return a << (b % 32); }},
    {"slt", slt, [](uint32_t a, uint32_t b) { return uint32_t(s32(a) < s32(b)); }},
    {"sltu", sltu, [](uint32_t a, uint32_t b) { return uint32_t(a < b); }},
    {"xor", xor_, [](uint32_t a, uint32_t b) { return a ^ b; }},
    {"srl", srl, [](uint32_t a, uint32_t b) { return a >> (b % 32); }},
    {"sra", sra, [](uint32_t a, uint32_t b) { return sra_ref(a, b % 32); }},
    {"or", or_, [](uint32_t a, uint32_t b) { return a | b; }},
    {"and", and_, [](uint32_t a, uint32_t b) { return a & b; }},
};

struct ICase {
    const char* name;
    EncImm enc;
    uint32_t (*ref)(uint32_t, int32_t);
};
const ICase kImmOps[] = {
    {"addi", addi, [](uint32_t a, int32_t i) { return a + uint32_t(i); }},
    {"slti", slti, [](uint32_t a, int32_t i) { return uint32_t(s32(a) < i); }},
    {"sltiu", sltiu,
     [](uint32_t a, int32_t i) { return uint32_t(a < uint32_t(i)); }}, // imm sign-extended first
    {"xori", xori, [](uint32_t a, int32_t i) { return a ^ uint32_t(i); }},
    {"ori", ori, [](uint32_t a, int32_t i) { return a | uint32_t(i); }},
    {"andi", andi, [](uint32_t a, int32_t i) { return a & uint32_t(i); }},
};

} // namespace

TEST_CASE("rv32i: register-register ALU ops match the host on edge and random operands", "[isa]") {
    TestMachine m;
    for (const RCase& op : kRegOps) {
        m.load_words({op.enc(10, 11, 12), kEbreak});
        Mismatches bad;
        for (uint32_t a : operands())
            for (uint32_t b : operands()) {
                uint32_t got = rerun(m, a, b), want = op.ref(a, b);
                bad.check(got == want,
                          fmt::format("{}(0x{:x}, 0x{:x}) = 0x{:x}, want 0x{:x}", op.name, a, b, got, want));
                bad.check(m.x(11) == a && m.x(12) == b, fmt::format("{} changed a source", op.name));
            }
        INFO(op.name);
        CHECK(bad.text == "");
    }
}

TEST_CASE("rv32i: the headline edge cases, stated outright", "[isa]") {
    TestMachine m;
    auto run1 = [&](uint32_t insn, uint32_t a, uint32_t b) {
        m.load_words({insn, kEbreak});
        return rerun(m, a, b);
    };
    CHECK(run1(add(10, 11, 12), 0x7FFFFFFF, 1) == 0x80000000); // overflow wraps, no trap
    CHECK(run1(sub(10, 11, 12), 0x80000000, 1) == 0x7FFFFFFF);
    CHECK(run1(slt(10, 11, 12), 0xFFFFFFFF, 0) == 1);  // -1 < 0
    CHECK(run1(sltu(10, 11, 12), 0xFFFFFFFF, 0) == 0); // 0xFFFFFFFF > 0
    CHECK(run1(slt(10, 11, 12), 0x7FFFFFFF, 0x80000000) == 0);
    CHECK(run1(sltu(10, 11, 12), 0x7FFFFFFF, 0x80000000) == 1);
    CHECK(run1(sll(10, 11, 12), 1, 33) == 2); // only the low 5 bits of rs2
    CHECK(run1(srl(10, 11, 12), 0x80000000, 0xFFFFFFFF) == 1);
    CHECK(run1(sra(10, 11, 12), 0x80000000, 63) == 0xFFFFFFFF);
    CHECK(run1(sra(10, 11, 12), 0x40000000, 32) == 0x40000000);
    CHECK(run1(srai(10, 11, 31), 0x80000000, 0) == 0xFFFFFFFF); // sign fill
    CHECK(run1(srai(10, 11, 4), 0x80000010, 0) == 0xF8000001);
    CHECK(run1(srli(10, 11, 31), 0x80000000, 0) == 1);
    CHECK(run1(slli(10, 11, 31), 3, 0) == 0x80000000);
    CHECK(run1(sltiu(10, 11, -1), 0xFFFFFFFE, 0) == 1);         // imm -1 compares as 0xFFFFFFFF
    CHECK(run1(sltiu(10, 11, 1), 0, 0) == 1);                   // seqz
    CHECK(run1(xori(10, 11, -1), 0x0F0F0F0F, 0) == 0xF0F0F0F0); // not
    CHECK(run1(andi(10, 11, -2048), 0xFFFFFFFF, 0) == 0xFFFFF800);
    run1(add(11, 11, 11), 0x40000001, 0);
    CHECK(m.x(11) == 0x80000002); // rd = rs1 = rs2
}

TEST_CASE("rv32i: register-immediate ALU ops and shifts by immediate", "[isa]") {
    TestMachine m;
    std::mt19937 rng(7);
    std::vector<int32_t> imms = {0, 1, -1, 2047, -2048, 0x555, -0x556};
    for (int i = 0; i < 4; ++i)
        imms.push_back(int32_t(rng() % 4096) - 2048);
    for (const ICase& op : kImmOps) {
        Mismatches bad;
        for (int32_t imm : imms) {
            m.load_words({op.enc(10, 11, imm), kEbreak});
            for (uint32_t a : operands()) {
                uint32_t got = rerun(m, a, 0), want = op.ref(a, imm);
                bad.check(got == want,
                          fmt::format("{}(0x{:x}, {}) = 0x{:x}, want 0x{:x}", op.name, a, imm, got, want));
            }
        }
        INFO(op.name);
        CHECK(bad.text == "");
    }
    Mismatches bad;
    for (uint32_t sh = 0; sh < 32; ++sh) {
        for (uint32_t a : operands()) {
            m.load_words({slli(10, 11, sh), srli(13, 11, sh), srai(14, 11, sh), kEbreak});
            uint32_t l = rerun(m, a, 0);
            bad.check(l == a << sh, fmt::format("slli(0x{:x}, {}) = 0x{:x}", a, sh, l));
            bad.check(m.x(13) == a >> sh, fmt::format("srli(0x{:x}, {}) = 0x{:x}", a, sh, m.x(13)));
            bad.check(m.x(14) == sra_ref(a, sh), fmt::format("srai(0x{:x}, {}) = 0x{:x}", a, sh, m.x(14)));
        }
    }
    CHECK(bad.text == "");
}

TEST_CASE("rv32i: lui and auipc", "[isa]") {
    TestMachine m;
    for (uint32_t imm20 : {0u, 1u, 0x12345u, 0x7FFFFu, 0x80000u, 0xFFFFFu}) {
        INFO(imm20);
        m.load_words({lui(10, imm20), kEbreak});
        CHECK(rerun(m, 0, 0) == imm20 << 12); // low 12 bits cleared, not kept from the sentinel
        // auipc adds to its own pc (here base + 8), wrapping at 2^32.
        m.load_words({kNop, kNop, auipc(10, imm20), kEbreak});
        CHECK(rerun(m, 0, 0) == kBase + 8 + (imm20 << 12));
    }
}

TEST_CASE("rv32i: x0 ignores writes and reads as zero", "[isa]") {
    TestMachine m;
    m.poke(TestMachine::kDataBase, 0x12345678);
    m.load_words({addi(0, 0, 5), add(0, 11, 12), lui(0, 0x12345), lw(0, 14, 0), jal(0, 4), add(10, 0, 11),
                  sub(13, 0, 11), or_(15, 0, 0), kEbreak});
    m.soc().fc().reset(kBase);
    m.x(11) = 0x1234, m.x(12) = 1, m.x(14) = TestMachine::kDataBase, m.x(15) = kSentinel;
    m.run();
    REQUIRE(m.ended_on_ebreak());
    CHECK(m.x(0) == 0);
    CHECK(m.x(10) == 0x1234);
    CHECK(m.x(13) == uint32_t(-0x1234));
    CHECK(m.x(15) == 0);
}

TEST_CASE("rv32i: branches, taken and not, forwards and backwards", "[isa]") {
    struct BCase {
        const char* name;
        uint32_t (*enc)(uint32_t, uint32_t, int32_t);
        bool (*taken)(uint32_t, uint32_t);
    };
    const BCase branches[] = {
        {"beq", beq, [](uint32_t a, uint32_t b) { return a == b; }},
        {"bne", bne, [](uint32_t a, uint32_t b) { return a != b; }},
        {"blt", blt, [](uint32_t a, uint32_t b) { return s32(a) < s32(b); }},
        {"bge", bge, [](uint32_t a, uint32_t b) { return s32(a) >= s32(b); }},
        {"bltu", bltu, [](uint32_t a, uint32_t b) { return a < b; }},
        {"bgeu", bgeu, [](uint32_t a, uint32_t b) { return a >= b; }},
    };
    TestMachine m;
    std::vector<uint32_t> ops = operands();
    ops.resize(14); // the edge values; all pairs
    for (const BCase& br : branches) {
        Mismatches bad;
        for (bool backward : {false, true}) {
            if (!backward) // x10 = 2 and the ebreak at +16 when taken, x10 = 1 and +8 when not
                m.load_words({br.enc(11, 12, 12), addi(10, 0, 1), kEbreak, addi(10, 0, 2), kEbreak});
            else // taken: back to +4 (x10 = 2, ebreak at +8); not taken: x10 = 1, ebreak at +20
                m.load_words(
                    {jal(0, 12), addi(10, 0, 2), kEbreak, br.enc(11, 12, -8), addi(10, 0, 1), kEbreak});
            for (uint32_t a : ops)
                for (uint32_t b : ops) {
                    bool want = br.taken(a, b);
                    uint32_t got = rerun(m, a, b);
                    uint32_t end_pc = kBase + (backward ? (want ? 8 : 20) : (want ? 16 : 8));
                    bad.check(got == (want ? 2u : 1u) && m.fault()->pc == end_pc,
                              fmt::format("{}(0x{:x}, 0x{:x}) {}: x10 = {}", br.name, a, b,
                                          backward ? "backward" : "forward", got));
                }
        }
        INFO(br.name);
        CHECK(bad.text == "");
    }
}

TEST_CASE("rv32i: branches reach their extreme offsets", "[isa]") {
    TestMachine m;
    const uint32_t at = kBase + 0x1000;
    m.load_words({addi(10, 0, 7), kEbreak}, kBase); // target of -4096
    m.poke(at + 4094, addi(10, 0, 9));              // target of +4094: a 32-bit insn at a halfword address
    m.poke(at + 4098, kEbreak);
    m.poke(at, beq(0, 0, -4096));
    CHECK(rerun(m, 0, 0, at) == 7);
    m.poke(at, bne(11, 0, 4094));
    CHECK(rerun(m, 1, 0, at) == 9);
    CHECK(m.fault()->pc == at + 4098);
}

TEST_CASE("rv32i: jal and jalr link pc + 4 and jump to the target", "[isa]") {
    TestMachine m;
    // +0x0C holds the target: x10 = 2, then ebreak at +0x10.
    const std::vector<uint32_t> tail = {addi(10, 0, 1), kEbreak, addi(10, 0, 2), kEbreak};
    auto program = [&](uint32_t first) {
        std::vector<uint32_t> p = {first};
        p.insert(p.end(), tail.begin(), tail.end());
        m.load_words(p);
    };
    program(jal(1, 12));
    CHECK(rerun(m, 0, 0) == 2);
    CHECK(m.x(1) == kBase + 4);
    program(jal(0, 12)); // no link
    CHECK(rerun(m, 0, 0) == 2);
    CHECK(m.x(0) == 0);
    m.load_words({jal(0, 16), addi(10, 0, 2), kEbreak, kNop, jal(5, -12)}); // backward, rd = t0
    CHECK(rerun(m, 0, 0) == 2);
    CHECK(m.x(5) == kBase + 20);
    struct JalrCase {
        uint32_t rs1_value;
        int32_t imm;
    };
    for (JalrCase c :
         {JalrCase{kBase + 0x0C, 0}, JalrCase{kBase + 0x0D, 0}, JalrCase{kBase + 0x0C, 1},
          JalrCase{kBase + 0x20, -20}, JalrCase{kBase + 0x20, -19}, JalrCase{kBase - 0x7F3, 2047}}) {
        INFO(fmt::format("rs1 0x{:x} imm {}", c.rs1_value, c.imm)); // bit 0 of the sum is cleared
        program(jalr(1, 11, c.imm));
        CHECK(rerun(m, c.rs1_value, 0) == 2);
        CHECK(m.x(1) == kBase + 4);
        CHECK(m.x(11) == c.rs1_value);
    }
    program(jalr(11, 11, 0)); // rd = rs1: the target uses the old value
    CHECK(rerun(m, kBase + 0x0C, 0) == 2);
    CHECK(m.x(11) == kBase + 4);
}

namespace {

constexpr uint32_t kData[4] = {0x80FF7F01, 0x7FFF8000, 0x12345678, 0xCAFEF00D};

struct LoadCase {
    const char* name;
    EncImm enc;
    unsigned size;
    bool sign;
};
const LoadCase kLoads[] = {{"lb", lb, 1, true},
                           {"lbu", lbu, 1, false},
                           {"lh", lh, 2, true},
                           {"lhu", lhu, 2, false},
                           {"lw", lw, 4, false}};

uint32_t host_load(unsigned offset, unsigned size, bool sign) {
    uint8_t bytes[16];
    std::memcpy(bytes, kData, sizeof bytes);
    uint32_t v = 0;
    std::memcpy(&v, bytes + offset, size);
    if (sign && size < 4 && (v >> (8 * size - 1)) & 1) v |= ~0u << (8 * size);
    return v;
}

} // namespace

TEST_CASE("rv32i: loads extend right at every offset, aligned or not, in L2 and FC TCDM", "[isa]") {
    TestMachine m;
    for (uint32_t base : {TestMachine::kDataBase, TestMachine::kTcdmBase}) {
        for (int i = 0; i < 4; ++i)
            m.poke(base + 4 * i, kData[i]);
        Mismatches bad;
        for (const LoadCase& ld : kLoads)
            for (unsigned off = 0; off + ld.size <= 16; ++off)
                for (int32_t imm : {0, -8, 2047, -2048}) { // rs1 = address - imm
                    m.load_words({ld.enc(10, 11, imm), kEbreak});
                    uint32_t got = rerun(m, base + off - uint32_t(imm), 0),
                             want = host_load(off, ld.size, ld.sign);
                    bad.check(got == want, fmt::format("{} at 0x{:x} (imm {}) = 0x{:x}, want 0x{:x}", ld.name,
                                                       base + off, imm, got, want));
                }
        INFO(fmt::format("base 0x{:x}", base));
        CHECK(bad.text == "");
    }
    // The sign/zero extension patterns, outright (and so a check of host_load too).
    CHECK((host_load(3, 1, true) == 0xFFFFFF80 && host_load(4, 2, true) == 0xFFFF8000));
    CHECK(host_load(4, 2, false) == 0x8000);
    m.load_words({lh(10, 11, 0), kEbreak});
    CHECK(rerun(m, TestMachine::kDataBase + 4, 0) == 0xFFFF8000);
    CHECK(rerun(m, TestMachine::kDataBase + 3, 0) == 0x0080); // misaligned across a word: 0x80, 0x00
    m.load_words({lb(10, 11, 3), kEbreak});
    CHECK(rerun(m, TestMachine::kDataBase, 0) == 0xFFFFFF80);
}

TEST_CASE("rv32i: stores write their width only, aligned or not", "[isa]") {
    struct StoreCase {
        const char* name;
        uint32_t (*enc)(uint32_t, uint32_t, int32_t);
        unsigned size;
    };
    const StoreCase stores[] = {{"sb", sb, 1}, {"sh", sh, 2}, {"sw", sw, 4}};
    TestMachine m;
    const uint32_t value = 0x12345678;
    for (uint32_t base : {TestMachine::kDataBase, TestMachine::kTcdmBase}) {
        Mismatches bad;
        for (const StoreCase& st : stores)
            for (unsigned off = 0; off + st.size <= 12; ++off)
                for (int32_t imm : {0, -5, 2047}) {
                    for (int i = 0; i < 4; ++i)
                        m.poke(base + 4 * i, 0xAAAAAAAA);
                    m.load_words({st.enc(12, 11, imm), kEbreak});
                    rerun(m, base + off - uint32_t(imm), value);
                    uint8_t want[16];
                    std::memset(want, 0xAA, sizeof want);
                    std::memcpy(want + off, &value, st.size); // the low bytes of rs2, little-endian
                    for (int i = 0; i < 4; ++i) {
                        uint32_t w;
                        std::memcpy(&w, want + 4 * i, 4);
                        uint32_t got = m.peek(base + 4 * i);
                        bad.check(got == w,
                                  fmt::format("{} at +{} (imm {}): word {} = 0x{:08x}, want 0x{:08x}",
                                              st.name, off, imm, i, got, w));
                    }
                }
        INFO(fmt::format("base 0x{:x}", base));
        CHECK(bad.text == "");
    }
}

TEST_CASE("rv32i: fence, fence.i and wfi retire as no-ops", "[isa]") {
    TestMachine m;
    m.load_words({addi(10, 0, 1), kFence, kFenceI, kWfi, addi(10, 10, 1), kEbreak});
    CHECK(rerun(m, 0, 0) == 2);
    CHECK(m.fault()->pc == kBase + 20);
}

TEST_CASE("rv32i: operand fields decode at the extremes of every format", "[isa]") {
    CHECK(decode(addi(31, 30, -2048)).imm == -2048);
    CHECK(decode(addi(31, 30, 2047)).imm == 2047);
    Decoded r = decode(sub(31, 30, 29));
    CHECK((r.rd == 31 && r.rs1 == 30 && r.rs2 == 29));
    Decoded s = decode(sw(31, 30, -2048));
    CHECK((s.imm == -2048 && s.rs2 == 31 && s.rs1 == 30));
    CHECK(decode(sb(1, 2, 2047)).imm == 2047);
    CHECK(decode(sh(1, 2, -1)).imm == -1);
    CHECK(decode(beq(1, 2, -4096)).imm == -4096);
    CHECK(decode(bgeu(1, 2, 4094)).imm == 4094);
    CHECK(decode(blt(1, 2, 0x800)).imm == 0x800); // bit 11 sits in instruction bit 7
    CHECK(decode(jal(1, -1048576)).imm == -1048576);
    CHECK(decode(jal(1, 1048574)).imm == 1048574);
    CHECK(decode(jal(1, 0x800)).imm == 0x800); // bit 11 sits in instruction bit 20
    CHECK(decode(lui(1, 0xFFFFF)).imm == int32_t(0xFFFFF000));
    CHECK(decode(srai(1, 2, 31)).imm == 31);
}
