// Xpulpv2 loads and stores (post-increment by an immediate or a register, register offset),
// p.elw, and the branches on an immediate, on the simulator against host references: rD and the
// updated rs1 for loads, the memory around the address for stores, the path taken for branches.
#include <catch2/catch.hpp>

#include "sim/isa/isa_table.h"
#include "tests/support/encode_xpulp.h"
#include "tests/support/xpulp_sweep.h"

using namespace gap8;
using namespace gap8::test;
using namespace gap8::test::xp;

namespace {

constexpr uint32_t kData = TestMachine::kTcdmBase + 0x1000; // a window of test data in FC TCDM
constexpr uint32_t kWindow = 64;

struct Size {
    uint32_t funct3;
    const char* name; ///< p.lb ...
    unsigned bytes;
    bool is_signed;
};
const Size kLoads[] = {{0, "p.lb", 1, true},
                       {1, "p.lh", 2, true},
                       {2, "p.lw", 4, false},
                       {4, "p.lbu", 1, false},
                       {5, "p.lhu", 2, false}};
const Size kStores[] = {{0, "p.sb", 1, false}, {1, "p.sh", 2, false}, {2, "p.sw", 4, false}};

uint8_t pattern(uint32_t offset) { return uint8_t(0x81 + offset * 37); } // both signs in every width

void fill(TestMachine& m) {
    for (uint32_t off = 0; off < kWindow; off += 4)
        m.poke(kData + off, uint32_t(pattern(off)) | uint32_t(pattern(off + 1)) << 8 |
                                uint32_t(pattern(off + 2)) << 16 | uint32_t(pattern(off + 3)) << 24);
}
/// The value a load of `s` returns at window offset `off`, from the pattern.
uint32_t expected_load(const Size& s, uint32_t off) {
    uint32_t v = 0;
    for (unsigned i = 0; i < s.bytes; ++i)
        v |= uint32_t(pattern(off + i)) << (8 * i);
    if (s.is_signed && s.bytes < 4 && (v >> (8 * s.bytes - 1)) & 1) v |= ~0u << (8 * s.bytes);
    return v;
}

const int32_t kIncrements[] = {0, 1, 2, 3, 4, 7, -1, -4, 2047, -2048, 0x7FFFFFFF};

enum class Mode { PostImm, PostReg, Offset };

} // namespace

TEST_CASE("xpulp mem: loads return the memory value and update rs1 as the form says", "[xpulp][isa]") {
    InsnRunner r;
    std::string bad;
    for (const Size& s : kLoads) {
        for (Mode mode : {Mode::PostImm, Mode::PostReg, Mode::Offset}) {
            for (int32_t inc : kIncrements) {
                if (mode == Mode::PostImm && (inc > 2047 || inc < -2048)) continue;
                uint32_t word = mode == Mode::PostImm   ? load_postinc(s.funct3, a0, a1, inc)
                                : mode == Mode::PostReg ? load_postinc_reg(s.funct3, a0, a1, a2)
                                                        : load_reg(s.funct3, a0, a1, a2);
                std::string want_text = mode == Mode::PostImm   ? fmt::format("{} a0, {}(a1!)", s.name, inc)
                                        : mode == Mode::PostReg ? fmt::format("{} a0, a2(a1!)", s.name)
                                                                : fmt::format("{} a0, a2(a1)", s.name);
                if (disassemble(word, 0) != want_text)
                    bad += disassemble(word, 0) + " != " + want_text + "; ";
                r.load(word);
                fill(r.machine());
                for (uint32_t off = 8; off < 24; ++off) {
                    // The offset form reads rs1 + rs2: split the address between them.
                    uint32_t rs1 = mode == Mode::Offset ? kData + off - uint32_t(inc) : kData + off;
                    if (!r.run({{a1, rs1}, {a2, uint32_t(inc)}})) {
                        bad += want_text + ": no ebreak; ";
                        break;
                    }
                    uint32_t want_rs1 = mode == Mode::Offset ? rs1 : rs1 + uint32_t(inc);
                    if (r.x(a0) != expected_load(s, off) || r.x(a1) != want_rs1 || r.x(a2) != uint32_t(inc))
                        bad += fmt::format("{} at +{}: rd 0x{:x} rs1 0x{:x}, want 0x{:x} 0x{:x}; ", want_text,
                                           off, r.x(a0), r.x(a1), expected_load(s, off), want_rs1);
                }
            }
        }
    }
    CHECK(bad == "");
}

TEST_CASE("xpulp mem: stores write the low bytes of rs2 and update rs1 as the form says", "[xpulp][isa]") {
    InsnRunner r;
    std::string bad;
    for (const Size& s : kStores) {
        for (Mode mode : {Mode::PostImm, Mode::PostReg, Mode::Offset}) {
            for (int32_t inc : kIncrements) {
                if (mode == Mode::PostImm && (inc > 2047 || inc < -2048)) continue;
                // rs3 (the register increment or offset) is a3.
                uint32_t word = mode == Mode::PostImm   ? store_postinc(s.funct3, a2, a1, inc)
                                : mode == Mode::PostReg ? store_postinc_reg(s.funct3, a2, a1, a3)
                                                        : store_reg(s.funct3, a2, a1, a3);
                std::string want_text = mode == Mode::PostImm   ? fmt::format("{} a2, {}(a1!)", s.name, inc)
                                        : mode == Mode::PostReg ? fmt::format("{} a2, a3(a1!)", s.name)
                                                                : fmt::format("{} a2, a3(a1)", s.name);
                if (disassemble(word, 0) != want_text)
                    bad += disassemble(word, 0) + " != " + want_text + "; ";
                r.load(word);
                for (uint32_t off = 8; off < 20; off += 3) {
                    for (uint32_t value : edge_values()) {
                        fill(r.machine());
                        uint32_t rs1 = mode == Mode::Offset ? kData + off - uint32_t(inc) : kData + off;
                        if (!r.run({{a1, rs1}, {a2, value}, {a3, uint32_t(inc)}})) {
                            bad += want_text + ": no ebreak; ";
                            break;
                        }
                        uint32_t want_rs1 = mode == Mode::Offset ? rs1 : rs1 + uint32_t(inc);
                        if (r.x(a1) != want_rs1) bad += fmt::format("{}: rs1 0x{:x}; ", want_text, r.x(a1));
                        for (uint32_t b = 0; b < kWindow; ++b) {
                            uint32_t got = (r.machine().peek(kData + (b & ~3u)) >> (8 * (b & 3))) & 0xFF;
                            bool written = b >= off && b < off + s.bytes;
                            uint32_t want = written ? (value >> (8 * (b - off))) & 0xFF : pattern(b);
                            if (got != want) {
                                bad += fmt::format("{} of 0x{:x} at +{}: byte +{} = 0x{:x}, want 0x{:x}; ",
                                                   want_text, value, off, b, got, want);
                                break;
                            }
                        }
                    }
                }
            }
        }
    }
    CHECK(bad == "");
}

TEST_CASE("xpulp mem: a post-increment load into its own base register keeps the loaded value",
          "[xpulp][isa]") {
    InsnRunner r;
    r.load(load_postinc(2, a1, a1, 4)); // p.lw a1, 4(a1!)
    fill(r.machine());
    REQUIRE(r.run({{a1, kData}}));
    CHECK(r.x(a1) == expected_load(kLoads[2], 0));
    r.load(load_postinc_reg(2, a1, a1, a2)); // p.lw a1, a2(a1!)
    REQUIRE(r.run({{a1, kData + 4}, {a2, 8}}));
    CHECK(r.x(a1) == expected_load(kLoads[2], 4));
}

TEST_CASE("xpulp mem: a faulting post-increment access leaves rd and rs1 unchanged", "[xpulp][isa]") {
    const uint32_t nowhere = 0x40000000; // nothing is mapped there
    for (uint32_t word : {load_postinc(2, a0, a1, 4), load_postinc_reg(2, a0, a1, a2),
                          store_postinc(2, a2, a1, 4), store_postinc_reg(2, a2, a1, a2)}) {
        INFO(disassemble(word, 0));
        InsnRunner r;
        r.load(word);
        CHECK_FALSE(r.run({{a0, 7}, {a1, nowhere}, {a2, 4}}));
        REQUIRE(r.machine().fault());
        CHECK(r.x(a0) == 7);
        CHECK(r.x(a1) == nowhere);
    }
}

TEST_CASE("xpulp mem: p.elw on memory is a 32-bit load", "[xpulp][isa]") {
    InsnRunner r;
    for (int32_t imm : {0, 4, -4, 13}) {
        uint32_t word = elw(a0, a1, imm);
        CHECK(disassemble(word, 0) == fmt::format("p.elw a0, {}(a1)", imm));
        r.load(word);
        fill(r.machine());
        REQUIRE(r.run({{a1, kData + 20 - uint32_t(imm)}}));
        CHECK(r.x(a0) == expected_load(kLoads[2], 20));
        CHECK(r.x(a1) == kData + 20 - uint32_t(imm));
    }
}

TEST_CASE("xpulp mem: p.beqimm / p.bneimm compare rs1 with the sign-extended imm5", "[xpulp][isa]") {
    InsnRunner r;
    std::string bad;
    for (uint32_t funct3 : {2u, 3u}) {
        for (int32_t imm = -16; imm < 16; ++imm) {
            // branch +8 over an addi a0, a0, 1: a0 stays 0 when taken
            uint32_t word = branch_imm(funct3, a1, imm, 8);
            std::string text = fmt::format("{} a1, {}, 0x{:x}", funct3 == 2 ? "p.beqimm" : "p.bneimm", imm,
                                           InsnRunner::kCode + 8);
            if (disassemble(word, InsnRunner::kCode) != text)
                bad += disassemble(word, InsnRunner::kCode) + " != " + text + "; ";
            r.load({word, addi(a0, a0, 1)});
            for (uint32_t v : {uint32_t(imm), uint32_t(imm + 1), uint32_t(imm - 1), uint32_t(imm) & 31, 0u,
                               0xFFFFFFFFu, 0x80000000u, 0x7FFFFFFFu}) {
                if (!r.run({{a1, v}})) bad += text + ": no ebreak; ";
                bool equal = int32_t(v) == imm;
                bool taken = funct3 == 2 ? equal : !equal;
                if (r.x(a0) != (taken ? 0u : 1u)) bad += fmt::format("{} with a1 = 0x{:x}; ", text, v);
            }
        }
    }
    CHECK(bad == "");
    // Backwards offsets are B-type offsets as for beq.
    CHECK(disassemble(branch_imm(2, a0, 5, -16), 0x1C000010) == "p.beqimm a0, 5, 0x1c000000");
}

TEST_CASE("xpulp mem: every load, store and branch entry of the table is tested", "[xpulp][isa]") {
    std::vector<uint32_t> words;
    for (const Size& s : kLoads)
        words.insert(words.end(), {load_postinc(s.funct3, a0, a1, 1), load_postinc_reg(s.funct3, a0, a1, a2),
                                   load_reg(s.funct3, a0, a1, a2)});
    for (const Size& s : kStores)
        words.insert(words.end(), {store_postinc(s.funct3, a2, a1, 1),
                                   store_postinc_reg(s.funct3, a2, a1, a3), store_reg(s.funct3, a2, a1, a3)});
    words.insert(words.end(), {elw(a0, a1, 0), branch_imm(2, a1, 0, 8), branch_imm(3, a1, 0, 8)});
    for (uint32_t opcode : {kCustom0, kCustom1, kLoad, kStore, 0x63u})
        CHECK(uncovered(xpulp_insns(), opcode, words) == "");
}

TEST_CASE("xpulp mem: register-offset stores read rs3, post-increment forms do not mark rs1 as a load",
          "[xpulp][isa]") {
    Decoded st = decode(store_reg(2, a2, a1, a3));
    CHECK(st.reads == (1u << a1 | 1u << a2 | 1u << a3));
    CHECK(st.rd == 0);
    Decoded ld = decode(load_postinc(2, a0, a1, 4));
    CHECK(ld.rd == a0);
    CHECK(ld.reads == 1u << a1);
}
