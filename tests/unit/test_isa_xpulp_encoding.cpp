// The Xpulpv2 / Xgap8 part of the instruction table against xpulpv2.md B4 (its MATCH/MASK rows,
// copied here by hand), against real toolchain disassembly, and against the decoder: random words
// of every entry decode back to it, and words outside B4's masks stay illegal.
#include <catch2/catch.hpp>

#include <random>

#include "sim/isa/decoder.h"
#include "sim/isa/disasm.h"
#include "sim/isa/exec_rv32i.h"
#include "sim/isa/isa_table.h"
#include "tests/support/encode_xpulp.h"
#include "tests/support/xpulp_sweep.h"

using namespace gap8;
using namespace gap8::test;
using namespace gap8::test::xp;

namespace {

struct Row {
    const char* name;
    uint32_t match, mask;
};
// xpulpv2.md B4, row by row (the rows that name one instruction, and the ones their notes spell out),
// then the two register bit-field forms B4 leaves out.
constexpr Row kB4[] = {
    {"pv.add.b", 0x00001057, 0xfe00707f},
    {"pv.sub.b", 0x08001057, 0xfe00707f},
    {"pv.avg.b", 0x10001057, 0xfe00707f},
    {"pv.min.b", 0x20001057, 0xfe00707f},
    {"pv.max.b", 0x30001057, 0xfe00707f},
    {"pv.max.sc.b", 0x30005057, 0xfe00707f},
    {"pv.max.sci.b", 0x30007057, 0xfc00707f},
    {"pv.maxu.b", 0x38001057, 0xfe00707f},
    {"pv.srl.b", 0x40001057, 0xfe00707f},
    {"pv.sra.b", 0x48001057, 0xfe00707f},
    {"pv.sll.b", 0x50001057, 0xfe00707f},
    {"pv.abs.b", 0x70001057, 0xfff0707f},
    {"pv.extract.b", 0x78007057, 0xfc00707f},
    {"pv.extractu.b", 0x90007057, 0xfc00707f},
    {"pv.insert.b", 0xb0007057, 0xfc00707f},
    {"pv.dotup.b", 0x80001057, 0xfe00707f},
    {"pv.dotusp.b", 0x88001057, 0xfe00707f},
    {"pv.dotsp.b", 0x98001057, 0xfe00707f},
    {"pv.sdotup.b", 0xa0001057, 0xfe00707f},
    {"pv.sdotusp.b", 0xa8001057, 0xfe00707f},
    {"pv.sdotsp.b", 0xb8001057, 0xfe00707f},
    {"pv.sdotsp.sc.b", 0xb8005057, 0xfe00707f},
    {"pv.sdotsp.h", 0xb8000057, 0xfe00707f},
    {"pv.shuffle2.b", 0xc8001057, 0xfe00707f},
    {"pv.pack.h", 0xd0000057, 0xfe00707f},
    {"pv.packhi.b", 0xd8001057, 0xfe00707f},
    {"pv.packlo.b", 0xe0001057, 0xfe00707f},
    {"pv.pack.h.h", 0xd0006057, 0xfc00707f},
    {"pv.pack.h.l", 0xd0004057, 0xfc00707f},
    {"p.mac", 0x42000033, 0xfe00707f},
    {"p.msu", 0x42001033, 0xfe00707f},
    {"p.clip", 0x14001033, 0xfe00707f},
    {"p.clipu", 0x14002033, 0xfe00707f},
    {"p.clipr", 0x14005033, 0xfe00707f},
    {"p.clipur", 0x14006033, 0xfe00707f},
    {"p.abs", 0x04000033, 0xfff0707f},
    {"p.min", 0x04004033, 0xfe00707f},
    {"p.minu", 0x04005033, 0xfe00707f},
    {"p.max", 0x04006033, 0xfe00707f},
    {"p.maxu", 0x04007033, 0xfe00707f},
    {"p.ff1", 0x10000033, 0xfff0707f},
    {"p.fl1", 0x10001033, 0xfff0707f},
    {"p.clb", 0x10002033, 0xfff0707f},
    {"p.cnt", 0x10003033, 0xfff0707f},
    {"p.exths", 0x10004033, 0xfff0707f},
    {"p.exthz", 0x10005033, 0xfff0707f},
    {"p.extbs", 0x10006033, 0xfff0707f},
    {"p.extbz", 0x10007033, 0xfff0707f},
    {"p.extract", 0xc0000033, 0xc000707f},
    {"p.extractu", 0xc0001033, 0xc000707f},
    {"p.insert", 0xc0002033, 0xc000707f},
    {"p.bclr", 0xc0003033, 0xc000707f},
    {"p.bset", 0xc0004033, 0xc000707f},
    {"p.extractr", 0x80000033, 0xfe00707f},
    {"p.bclrr", 0x80003033, 0xfe00707f},
    {"p.bsetr", 0x80004033, 0xfe00707f},
    {"p.addN", 0x0000205b, 0xc000707f},
    {"p.mulsN", 0x8000005b, 0xc000707f},
    {"p.macsN", 0x8000105b, 0xc000707f},
    {"p.beqimm", 0x00002063, 0x0000707f},
    {"p.bneimm", 0x00003063, 0x0000707f},
    {"p.lb", 0x0000000b, 0x0000707f},
    {"p.lh", 0x0000100b, 0x0000707f},
    {"p.lw", 0x0000200b, 0x0000707f},
    {"p.lbu", 0x0000400b, 0x0000707f},
    {"p.lhu", 0x0000500b, 0x0000707f},
    {"p.lw", 0x2000700b, 0xfe00707f},
    {"p.lw", 0x20007003, 0xfe00707f},
    {"p.sb", 0x0000002b, 0x0000707f},
    {"p.sh", 0x0000102b, 0x0000707f},
    {"p.sw", 0x0000202b, 0x0000707f},
    {"p.sw", 0x0000602b, 0xfe00707f},
    {"p.sw", 0x00006023, 0xfe00707f},
    {"p.elw", 0x00006003, 0x0000707f},
    {"lp.starti", 0x0000007b, 0x00007f7f},
    {"lp.endi", 0x0000107b, 0x00007f7f},
    {"lp.count", 0x0000207b, 0x00007f7f},
    {"lp.counti", 0x0000307b, 0x00007f7f},
    {"lp.setup", 0x0000407b, 0x00007f7f},
    {"lp.setupi", 0x0000507b, 0x00007f7f},
    // Not in B4: the other register bit-field forms of GVSoC's GAP decoder (isa_riscv_gen.py pulp_v2).
    {"p.extractur", 0x80001033, 0xfe00707f},
    {"p.insertr", 0x80002033, 0xfe00707f},
};

} // namespace

TEST_CASE("xpulp encoding: the table has B4's MATCH and MASK for every row", "[xpulp][isa]") {
    for (const Row& row : kB4) {
        INFO(row.name << " 0x" << std::hex << row.match);
        const InsnSpec* s = spec_of(decode(row.match));
        REQUIRE(s);
        CHECK(s->name == row.name);
        CHECK(s->match == row.match);
        CHECK(s->mask == row.mask);
    }
}

TEST_CASE("xpulp encoding: disassembly matches real toolchain output", "[xpulp][isa]") {
    // objdump lines quoted in xpulpv2.md B4 and gap8.md B2 (the toolchain prints no spaces after commas).
    CHECK(disassemble(0xb88e17d7, 0) == "pv.sdotsp.b a5, t3, s0");
    CHECK(disassemble(0x987797d7, 0) == "pv.dotsp.b a5, a5, t2");
    CHECK(disassemble(0x00c340fb, 0x1c00865c) == "lp.setup x1, t1, 0x1c008674");
}

TEST_CASE("xpulp encoding: the GAP toolchain's operand syntax", "[xpulp][isa]") {
    const uint32_t pc = 0x1C000000;
    CHECK(disassemble(load_postinc(2, a0, a1, 4), pc) == "p.lw a0, 4(a1!)");
    CHECK(disassemble(load_postinc(0, a0, a1, -1), pc) == "p.lb a0, -1(a1!)");
    CHECK(disassemble(load_postinc_reg(2, a0, a1, a2), pc) == "p.lw a0, a2(a1!)");
    CHECK(disassemble(load_reg(2, a0, a1, a2), pc) == "p.lw a0, a2(a1)");
    CHECK(disassemble(load_reg(5, a0, a1, a2), pc) == "p.lhu a0, a2(a1)");
    CHECK(disassemble(store_postinc(2, a0, a1, 4), pc) == "p.sw a0, 4(a1!)");
    CHECK(disassemble(store_postinc_reg(1, a0, a1, a2), pc) == "p.sh a0, a2(a1!)");
    CHECK(disassemble(store_reg(0, a0, a1, a2), pc) == "p.sb a0, a2(a1)");
    CHECK(disassemble(elw(a0, a1, 8), pc) == "p.elw a0, 8(a1)");
    CHECK(disassemble(bitfield(0, a0, a1, 7, 8), pc) == "p.extract a0, a1, 7, 8");
    CHECK(disassemble(clip_imm(1, a0, a1, 8), pc) == "p.clip a0, a1, 8");
    CHECK(disassemble(op_r(0b0001010, 5, a0, a1, a2), pc) == "p.clipr a0, a1, a2");
    CHECK(disassemble(norm(0b00, 2, a0, a1, a2, 3), pc) == "p.addN a0, a1, a2, 3");
    CHECK(disassemble(pv_sci(0b000000, kSciB, a0, a1, -3), pc) == "pv.add.sci.b a0, a1, -3");
    CHECK(disassemble(pv_sci(0b010000, kSciH, a0, a1, 63), pc) == "pv.srl.sci.h a0, a1, 63");
    CHECK(disassemble(pv_rr(0b101110, kScH, a0, a1, a2), pc) == "pv.sdotsp.sc.h a0, a1, a2");
    CHECK(disassemble(pv_rr(0b011100, kH, a0, a1, 0), pc) == "pv.abs.h a0, a1");
    CHECK(disassemble(branch_imm(2, a0, 5, 16), pc) == "p.beqimm a0, 5, 0x1c000010");
    CHECK(disassemble(branch_imm(3, a0, -16, -4), pc + 8) == "p.bneimm a0, -16, 0x1c000004");
}

TEST_CASE("xpulp encoding: random words of every entry decode back to it", "[xpulp][isa]") {
    std::mt19937 rng(31);
    for (const InsnSpec& s : xpulp_insns()) {
        std::string bad;
        for (int k = 0; k < 300; ++k) {
            uint32_t w = k == 0 ? s.match : (rng() & ~s.mask) | s.match;
            const InsnSpec* got = spec_of(decode(w));
            if (!got || got->match != s.match || got->mask != s.mask || got->print != s.print)
                bad += fmt::format("0x{:08x} -> {}; ", w, got ? got->name : "illegal");
            else if (!disassemble(w, 0).starts_with(std::string(s.name) + " "))
                bad += fmt::format("0x{:08x} prints \"{}\"; ", w, disassemble(w, 0));
        }
        INFO(s.name);
        CHECK(bad == "");
    }
}

TEST_CASE("xpulp encoding: words just outside B4's masks are illegal", "[xpulp][isa]") {
    const uint32_t kIllegalWords[] = {
        pv_rr(0b000000, kB, a0, a1, a2) | 1u << 25,   // pv.add.b with bit 25 set
        pv_rr(0b101110, kScB, a0, a1, a2) | 1u << 25, // pv.sdotsp.sc.b with bit 25 set
        pv_rr(0b011100, kB, a0, a1, a2),              // pv.abs.b with rs2 != 0
        op_r(0b0000010, 0, a0, a1, a2),               // p.abs with rs2 != 0
        op_r(0b0001000, 0, a0, a1, a2),               // p.ff1 with rs2 != 0
        op_r(0b1000000, 5, a0, a1, a2),               // funct7 1000000, funct3 101: no bit-field operation
        hwloop(0, 0, 4, 0) | 1u << 8,                 // lp.starti with bits 11:8 != 0
        hwloop(6, 0, 4, 0),                           // HWLOOP funct3 110
        load_postinc(3, a0, a1, 4),                   // custom-0 funct3 011
        enc_r(0b0000001, a2, a1, 7, a0, kCustom0),    // register post-increment load, unknown funct7
        store_postinc(3, a0, a1, 4),                  // custom-1 funct3 011
        enc_r(0b0000001, a2, a1, 6, a3, kStore),      // register-offset p.sw with funct7 != 0
    };
    for (uint32_t w : kIllegalWords) {
        INFO(fmt::format("0x{:08x}", w));
        Decoded d = decode(w);
        CHECK(spec_of(d) == nullptr);
        CHECK(d.exec == &exec::illegal);
    }
}
