// GAP8's Xpulpv2 + Xgap8 instructions (RI5CY v2), with the GAP toolchain's mnemonics. Encodings:
// xpulpv2.md B4 (from GVSoC's GAP decoder tables); the funct6 of the SIMD operations B4 does not
// list are GVSoC's isa_riscv_gen.py pulp_v2 values. SIMD funct3: 000 .h, 001 .b, 100 .sc.h,
// 101 .sc.b, 110 .sci.h, 111 .sci.b; the vector and .sc forms need bit 25 = 0 (B4's masks).
#include <array>

#include "sim/isa/exec_hwloop.h"
#include "sim/isa/exec_xpulp.h"
#include "sim/isa/exec_xpulp_simd.h"
#include "sim/isa/isa_table.h"

namespace gap8 {

namespace {

using F = Fmt;
using P = Print;
using T = TimingClass;
using PC = PowerClass; // given only where it differs from default_power_class(timing)
using exec::simd::Src;
namespace x = exec;
namespace s = exec::simd;

constexpr uint32_t kR = 0xFE00707F;    // funct7, funct3, opcode
constexpr uint32_t kR1 = 0xFFF0707F;   // and rs2 = 0
constexpr uint32_t kI = 0x0000707F;    // funct3, opcode
constexpr uint32_t kTop2 = 0xC000707F; // bits 31:30, funct3, opcode
constexpr uint32_t kSci = 0xFC00707F;  // funct6, funct3, opcode
constexpr uint32_t kLoop = 0x00007F7F; // funct3, bits 11:8 = 0, opcode

/// An OP-V (1010111) SIMD encoding.
constexpr uint32_t pv(uint32_t funct6, uint32_t funct3) { return funct6 << 26 | funct3 << 12 | 0x57; }

// The six forms of an operation as ExecFn templates on (width, operand source).
// Each also gives its power class: dot products are SimdDot, lanewise operations Simd.
template <class Op>
struct Lanewise {
    static constexpr PowerClass power = PC::Simd;
    template <int W, Src S>
    static constexpr ExecFn fn = &s::lanewise<Op, W, S>;
};
template <bool kSignedA, bool kSignedB, bool kAccumulate>
struct Dot {
    static constexpr PowerClass power = PC::SimdDot;
    template <int W, Src S>
    static constexpr ExecFn fn = &s::dot<kSignedA, kSignedB, W, S, kAccumulate>;
};
using Dotup = Dot<false, false, false>;
using Dotusp = Dot<false, true, false>;
using Dotsp = Dot<true, true, false>;
using Sdotup = Dot<false, false, true>;
using Sdotusp = Dot<false, true, true>;
using Sdotsp = Dot<true, true, true>;

/// One packed-SIMD row: timing class Simd, the power class of the operation `Ops` (Simd or SimdDot).
template <class Ops, int W, Src S>
constexpr InsnSpec pv_row(std::string_view name, uint32_t match, uint32_t mask, Fmt fmt, Print print) {
    return {name, match, mask, fmt, print, Ops::template fn<W, S>, T::Simd, kNoConstraint, Ops::power};
}

// .h, .sc.h, .sci.h, .b, .sc.b, .sci.b: `vf` is the vector/.sc format, `sf` the .sci one.
#define GAP8_PV_FORMS(name, funct6, ops, vf, sf)                                                             \
    pv_row<ops, 16, Src::Vec>("pv." name ".h", pv(funct6, 0), kR, vf, P::RdRs1Rs2),                          \
        pv_row<ops, 16, Src::Scalar>("pv." name ".sc.h", pv(funct6, 4), kR, vf, P::RdRs1Rs2),                \
        pv_row<ops, 16, Src::Imm>("pv." name ".sci.h", pv(funct6, 6), kSci, sf, P::RdRs1Imm),                \
        pv_row<ops, 8, Src::Vec>("pv." name ".b", pv(funct6, 1), kR, vf, P::RdRs1Rs2),                       \
        pv_row<ops, 8, Src::Scalar>("pv." name ".sc.b", pv(funct6, 5), kR, vf, P::RdRs1Rs2),                 \
        pv_row<ops, 8, Src::Imm>("pv." name ".sci.b", pv(funct6, 7), kSci, sf, P::RdRs1Imm)

constexpr auto kTable = std::to_array<InsnSpec>({
    // ---- hardware loops (L = bit 7) ----
    {"lp.starti", 0x0000007B, kLoop, F::HwLoop, P::LoopTarget, x::lp_starti, T::HwLoop},
    {"lp.endi", 0x0000107B, kLoop, F::HwLoop, P::LoopTarget, x::lp_endi, T::HwLoop},
    {"lp.count", 0x0000207B, kLoop, F::HwLoopRs1, P::LoopRs1, x::lp_count, T::HwLoop},
    {"lp.counti", 0x0000307B, kLoop, F::HwLoop, P::LoopImm, x::lp_counti, T::HwLoop},
    {"lp.setup", 0x0000407B, kLoop, F::HwLoopRs1, P::LoopRs1Target, x::lp_setup, T::HwLoop},
    {"lp.setupi", 0x0000507B, kLoop, F::HwLoop, P::LoopImmTarget, x::lp_setupi, T::HwLoop},
    // ---- post-increment loads rD, imm(rs1!) (custom-0) ----
    {"p.lb", 0x0000000B, kI, F::I, P::RdImmRs1Inc, x::load_postinc_imm<uint8_t, int8_t>, T::Load},
    {"p.lh", 0x0000100B, kI, F::I, P::RdImmRs1Inc, x::load_postinc_imm<uint16_t, int16_t>, T::Load},
    {"p.lw", 0x0000200B, kI, F::I, P::RdImmRs1Inc, x::load_postinc_imm<uint32_t, uint32_t>, T::Load},
    {"p.lbu", 0x0000400B, kI, F::I, P::RdImmRs1Inc, x::load_postinc_imm<uint8_t, uint8_t>, T::Load},
    {"p.lhu", 0x0000500B, kI, F::I, P::RdImmRs1Inc, x::load_postinc_imm<uint16_t, uint16_t>, T::Load},
    // ---- register post-increment loads rD, rs2(rs1!) (custom-0, funct3 111) ----
    {"p.lb", 0x0000700B, kR, F::R, P::RdRs2Rs1Inc, x::load_postinc_reg<uint8_t, int8_t>, T::Load},
    {"p.lh", 0x1000700B, kR, F::R, P::RdRs2Rs1Inc, x::load_postinc_reg<uint16_t, int16_t>, T::Load},
    {"p.lw", 0x2000700B, kR, F::R, P::RdRs2Rs1Inc, x::load_postinc_reg<uint32_t, uint32_t>, T::Load},
    {"p.lbu", 0x4000700B, kR, F::R, P::RdRs2Rs1Inc, x::load_postinc_reg<uint8_t, uint8_t>, T::Load},
    {"p.lhu", 0x5000700B, kR, F::R, P::RdRs2Rs1Inc, x::load_postinc_reg<uint16_t, uint16_t>, T::Load},
    // ---- register-offset loads rD, rs2(rs1) (LOAD funct3 111) and p.elw (LOAD funct3 110) ----
    {"p.lb", 0x00007003, kR, F::R, P::RdRs2Rs1, x::load_reg<uint8_t, int8_t>, T::Load},
    {"p.lh", 0x10007003, kR, F::R, P::RdRs2Rs1, x::load_reg<uint16_t, int16_t>, T::Load},
    {"p.lw", 0x20007003, kR, F::R, P::RdRs2Rs1, x::load_reg<uint32_t, uint32_t>, T::Load},
    {"p.lbu", 0x40007003, kR, F::R, P::RdRs2Rs1, x::load_reg<uint8_t, uint8_t>, T::Load},
    {"p.lhu", 0x50007003, kR, F::R, P::RdRs2Rs1, x::load_reg<uint16_t, uint16_t>, T::Load},
    {"p.elw", 0x00006003, kI, F::I, P::RdImmRs1, x::p_elw, T::Elw},
    // ---- stores: rs2, imm(rs1!) (custom-1); rs2, rs3(rs1!) (custom-1); rs2, rs3(rs1) (STORE) ----
    {"p.sb", 0x0000002B, kI, F::S, P::Rs2ImmRs1Inc, x::store_postinc_imm<uint8_t>, T::Store},
    {"p.sh", 0x0000102B, kI, F::S, P::Rs2ImmRs1Inc, x::store_postinc_imm<uint16_t>, T::Store},
    {"p.sw", 0x0000202B, kI, F::S, P::Rs2ImmRs1Inc, x::store_postinc_imm<uint32_t>, T::Store},
    {"p.sb", 0x0000402B, kR, F::SReg, P::Rs2Rs3Rs1Inc, x::store_postinc_reg<uint8_t>, T::Store},
    {"p.sh", 0x0000502B, kR, F::SReg, P::Rs2Rs3Rs1Inc, x::store_postinc_reg<uint16_t>, T::Store},
    {"p.sw", 0x0000602B, kR, F::SReg, P::Rs2Rs3Rs1Inc, x::store_postinc_reg<uint32_t>, T::Store},
    {"p.sb", 0x00004023, kR, F::SReg, P::Rs2Rs3Rs1, x::store_reg<uint8_t>, T::Store},
    {"p.sh", 0x00005023, kR, F::SReg, P::Rs2Rs3Rs1, x::store_reg<uint16_t>, T::Store},
    {"p.sw", 0x00006023, kR, F::SReg, P::Rs2Rs3Rs1, x::store_reg<uint32_t>, T::Store},
    // ---- ALU (OP) ----
    {"p.mac", 0x42000033, kR, F::RAcc, P::RdRs1Rs2, x::p_mac, T::Mac},
    {"p.msu", 0x42001033, kR, F::RAcc, P::RdRs1Rs2, x::p_msu, T::Mac},
    {"p.clip", 0x14001033, kR, F::IShift, P::RdRs1Imm, x::p_clip, T::Alu},
    {"p.clipu", 0x14002033, kR, F::IShift, P::RdRs1Imm, x::p_clipu, T::Alu},
    {"p.clipr", 0x14005033, kR, F::R, P::RdRs1Rs2, x::p_clipr, T::Alu},
    {"p.clipur", 0x14006033, kR, F::R, P::RdRs1Rs2, x::p_clipur, T::Alu},
    {"p.abs", 0x04000033, kR1, F::R, P::RdRs1, x::p_abs, T::Alu},
    {"p.min", 0x04004033, kR, F::R, P::RdRs1Rs2, x::p_min, T::Alu},
    {"p.minu", 0x04005033, kR, F::R, P::RdRs1Rs2, x::p_minu, T::Alu},
    {"p.max", 0x04006033, kR, F::R, P::RdRs1Rs2, x::p_max, T::Alu},
    {"p.maxu", 0x04007033, kR, F::R, P::RdRs1Rs2, x::p_maxu, T::Alu},
    {"p.ff1", 0x10000033, kR1, F::R, P::RdRs1, x::p_ff1, T::Alu},
    {"p.fl1", 0x10001033, kR1, F::R, P::RdRs1, x::p_fl1, T::Alu},
    {"p.clb", 0x10002033, kR1, F::R, P::RdRs1, x::p_clb, T::Alu},
    {"p.cnt", 0x10003033, kR1, F::R, P::RdRs1, x::p_cnt, T::Alu},
    {"p.exths", 0x10004033, kR1, F::R, P::RdRs1, x::p_exths, T::Alu},
    {"p.exthz", 0x10005033, kR1, F::R, P::RdRs1, x::p_exthz, T::Alu},
    {"p.extbs", 0x10006033, kR1, F::R, P::RdRs1, x::p_extbs, T::Alu},
    {"p.extbz", 0x10007033, kR1, F::R, P::RdRs1, x::p_extbz, T::Alu},
    {"p.extract", 0xC0000033, kTop2, F::BitField, P::RdRs1SizeOff, x::p_extract, T::Alu},
    {"p.extractu", 0xC0001033, kTop2, F::BitField, P::RdRs1SizeOff, x::p_extractu, T::Alu},
    {"p.insert", 0xC0002033, kTop2, F::BitFieldAcc, P::RdRs1SizeOff, x::p_insert, T::Alu},
    {"p.bclr", 0xC0003033, kTop2, F::BitField, P::RdRs1SizeOff, x::p_bclr, T::Alu},
    {"p.bset", 0xC0004033, kTop2, F::BitField, P::RdRs1SizeOff, x::p_bset, T::Alu},
    {"p.extractr", 0x80000033, kR, F::R, P::RdRs1Rs2, x::p_extractr, T::Alu},
    // Not in B4: GVSoC's GAP decoder (pulp_v2 'p.extractu' / 'p.insert', register forms).
    {"p.extractur", 0x80001033, kR, F::R, P::RdRs1Rs2, x::p_extractur, T::Alu},
    {"p.insertr", 0x80002033, kR, F::RAcc, P::RdRs1Rs2, x::p_insertr, T::Alu},
    {"p.bclrr", 0x80003033, kR, F::R, P::RdRs1Rs2, x::p_bclrr, T::Alu},
    {"p.bsetr", 0x80004033, kR, F::R, P::RdRs1Rs2, x::p_bsetr, T::Alu},
    // ---- add / multiply with normalisation (custom-2) ----
    {"p.addN", 0x0000205B, kTop2, F::RShift, P::RdRs1Rs2Imm, x::p_addN, T::Alu},
    {"p.mulsN", 0x8000005B, kTop2, F::RShift, P::RdRs1Rs2Imm, x::p_mulsN, T::Mac, kNoConstraint, PC::Mul},
    {"p.macsN", 0x8000105B, kTop2, F::RShiftAcc, P::RdRs1Rs2Imm, x::p_macsN, T::Mac},
    // ---- branches on an immediate (BRANCH funct3 010 / 011) ----
    {"p.beqimm", 0x00002063, kI, F::BImm, P::Rs1ImmTarget, x::p_beqimm, T::Branch},
    {"p.bneimm", 0x00003063, kI, F::BImm, P::Rs1ImmTarget, x::p_bneimm, T::Branch},
    // ---- packed SIMD (OP-V); .sci immediates signed except for the unsigned operations ----
    GAP8_PV_FORMS("add", 0b000000, Lanewise<s::Add>, F::R, F::SimdImm),
    GAP8_PV_FORMS("sub", 0b000010, Lanewise<s::Sub>, F::R, F::SimdImm),
    GAP8_PV_FORMS("avg", 0b000100, Lanewise<s::Avg>, F::R, F::SimdImm),
    GAP8_PV_FORMS("min", 0b001000, Lanewise<s::Min>, F::R, F::SimdImm),
    GAP8_PV_FORMS("minu", 0b001010, Lanewise<s::Minu>, F::R, F::SimdImmU),
    GAP8_PV_FORMS("max", 0b001100, Lanewise<s::Max>, F::R, F::SimdImm),
    GAP8_PV_FORMS("maxu", 0b001110, Lanewise<s::Maxu>, F::R, F::SimdImmU),
    GAP8_PV_FORMS("srl", 0b010000, Lanewise<s::Srl>, F::R, F::SimdImmU),
    GAP8_PV_FORMS("sra", 0b010010, Lanewise<s::Sra>, F::R, F::SimdImm),
    GAP8_PV_FORMS("sll", 0b010100, Lanewise<s::Sll>, F::R, F::SimdImmU),
    {"pv.abs.h", 0x70000057, kR1, F::R, P::RdRs1, s::abs<16>, T::Simd},
    {"pv.abs.b", 0x70001057, kR1, F::R, P::RdRs1, s::abs<8>, T::Simd},
    {"pv.extract.h", pv(0b011110, 6), kSci, F::SimdImmU, P::RdRs1Imm, s::extract<16>, T::Simd},
    {"pv.extract.b", pv(0b011110, 7), kSci, F::SimdImmU, P::RdRs1Imm, s::extract<8>, T::Simd},
    {"pv.extractu.h", pv(0b100100, 6), kSci, F::SimdImmU, P::RdRs1Imm, s::extractu<16>, T::Simd},
    {"pv.extractu.b", pv(0b100100, 7), kSci, F::SimdImmU, P::RdRs1Imm, s::extractu<8>, T::Simd},
    {"pv.insert.h", pv(0b101100, 6), kSci, F::SimdImmUAcc, P::RdRs1Imm, s::insert<16>, T::Simd},
    {"pv.insert.b", pv(0b101100, 7), kSci, F::SimdImmUAcc, P::RdRs1Imm, s::insert<8>, T::Simd},
    GAP8_PV_FORMS("dotup", 0b100000, Dotup, F::R, F::SimdImmU),
    GAP8_PV_FORMS("dotusp", 0b100010, Dotusp, F::R, F::SimdImm),
    GAP8_PV_FORMS("dotsp", 0b100110, Dotsp, F::R, F::SimdImm),
    GAP8_PV_FORMS("sdotup", 0b101000, Sdotup, F::RAcc, F::SimdImmUAcc),
    GAP8_PV_FORMS("sdotusp", 0b101010, Sdotusp, F::RAcc, F::SimdImmAcc),
    GAP8_PV_FORMS("sdotsp", 0b101110, Sdotsp, F::RAcc, F::SimdImmAcc),
    {"pv.shuffle2.h", pv(0b110010, 0), kR, F::RAcc, P::RdRs1Rs2, s::shuffle2<16>, T::Simd},
    {"pv.shuffle2.b", pv(0b110010, 1), kR, F::RAcc, P::RdRs1Rs2, s::shuffle2<8>, T::Simd},
    {"pv.pack.h", pv(0b110100, 0), kR, F::R, P::RdRs1Rs2, s::pack_h, T::Simd},
    {"pv.packhi.b", pv(0b110110, 1), kR, F::RAcc, P::RdRs1Rs2, s::packhi_b, T::Simd},
    {"pv.packlo.b", pv(0b111000, 1), kR, F::RAcc, P::RdRs1Rs2, s::packlo_b, T::Simd},
    // Xgap8: bit 25 is not decoded.
    {"pv.pack.h.h", pv(0b110100, 6), kSci, F::R, P::RdRs1Rs2, s::pack_h_h, T::Simd},
    {"pv.pack.h.l", pv(0b110100, 4), kSci, F::R, P::RdRs1Rs2, s::pack_h, T::Simd},
});

#undef GAP8_PV_FORMS

} // namespace

std::span<const InsnSpec> xpulp_insns() { return kTable; }

} // namespace gap8
