#pragma once
// The instruction table: the single source for the decoder, the disassembler and
// the encoding-overlap test. One line per instruction: its mnemonic, match and
// mask, how its operands are laid out, how it prints, its semantics, its
// timing class and its power class.
#include <cstdint>
#include <span>
#include <string_view>

#include "sim/isa/decoded.h"

namespace gap8 {

/// Where the operands sit in the encoding.
enum class Fmt : uint8_t {
    R,
    I,
    IShift,
    S,
    B,
    U,
    J,
    Csr,
    CsrImm,
    None,
    // compressed (rd'/rs1'/rs2' are x8..x15)
    CAddi4spn,
    CLw,
    CSw,
    CAddi,
    CJal,
    CJ,
    CLi,
    CAddi16sp,
    CLui,
    CShift,
    CAndi,
    CArith,
    CBranch,
    CSlli,
    CLwsp,
    CJr,
    CMv,
    CJalr,
    CAdd,
    CSwsp,
    CNone,
    // Xpulpv2 / Xgap8 (xpulpv2.md B4). "Acc": rd is also a source (accumulate or merge).
    RAcc,        ///< R, and rd is read (p.mac, pv.sdot*, pv.shuffle2, pv.packhi/lo)
    SimdImm,     ///< rd, rs1, imm6 = {bits[24:20], bit 25} sign-extended (.sci)
    SimdImmU,    ///< rd, rs1, imm6 zero-extended (.sci of unsigned ops, element indices)
    SimdImmAcc,  ///< SimdImm, and rd is read
    SimdImmUAcc, ///< SimdImmU, and rd is read
    BitField,    ///< rd, rs1, imm = bits[29:20] = Is3 << 5 | Is2 (size - 1, offset)
    BitFieldAcc, ///< BitField, and rd is read (p.insert)
    RShift,      ///< rd, rs1, rs2, imm = Is3 = bits[29:25] (p.addN, p.mulsN)
    RShiftAcc,   ///< RShift, and rd is read (p.macsN)
    SReg,        ///< rs1, rs2 (data), imm = rs3 = bits[11:7], a register number (p.sw rs2, rs3(rs1))
    BImm,        ///< rs1, imm = the B-type offset; the imm5 compared with is bits[24:20]
    HwLoop,      ///< imm = uimm12 = bits[31:20]; L = bit 7 (lp.starti/endi/counti/setupi)
    HwLoopRs1,   ///< HwLoop, and rs1 is read (lp.count, lp.setup)
};

/// How the disassembler prints the operands.
enum class Print : uint8_t {
    RdRs1Rs2,
    RdRs1Imm,
    RdImmRs1,
    Rs2ImmRs1,
    Rs1Rs2Target,
    RdUpper,
    RdTarget,
    RdCsrRs1,
    RdCsrZimm,
    None,
    RdRs2,
    RdImm,
    Rs1Target,
    Target,
    Rs1,
    // Xpulpv2 / Xgap8, in the GAP toolchain's syntax.
    RdRs1,         ///< p.abs a0, a1
    RdImmRs1Inc,   ///< p.lw a0, 4(a1!)
    RdRs2Rs1Inc,   ///< p.lw a0, a2(a1!)
    RdRs2Rs1,      ///< p.lw a0, a2(a1)
    Rs2ImmRs1Inc,  ///< p.sw a0, 4(a1!)
    Rs2Rs3Rs1Inc,  ///< p.sw a0, a2(a1!)
    Rs2Rs3Rs1,     ///< p.sw a0, a2(a1)
    RdRs1Rs2Imm,   ///< p.addN a0, a1, a2, 3
    RdRs1SizeOff,  ///< p.extract a0, a1, 7, 8 (Is3, Is2)
    Rs1ImmTarget,  ///< p.beqimm a0, 5, 0x1c000010
    LoopTarget,    ///< lp.starti x0, 0x1c000010
    LoopImm,       ///< lp.counti x0, 10
    LoopRs1,       ///< lp.count x0, t1
    LoopRs1Target, ///< lp.setup x1, t1, 0x1c000020
    LoopImmTarget, ///< lp.setupi x1, 10, 0x1c000020
};

/// Operand constraints of reserved encodings (the decoder reports them illegal).
enum Constraint : uint8_t {
    kNoConstraint = 0,
    kRdNonZero = 1,
    kRs1NonZero = 2,
    kImmNonZero = 4,
};

/// The power class an entry has unless it says otherwise: the one its timing class implies
/// (the choices are explained at PowerClass). Entries that differ give theirs explicitly.
constexpr PowerClass default_power_class(TimingClass t) {
    switch (t) {
    case TimingClass::Alu: return PowerClass::Alu;
    case TimingClass::Mul:
    case TimingClass::Mulh: return PowerClass::Mul;
    case TimingClass::Div: return PowerClass::Div;
    case TimingClass::Load:
    case TimingClass::Elw: return PowerClass::Load;
    case TimingClass::Store: return PowerClass::Store;
    case TimingClass::Branch:
    case TimingClass::Jal:
    case TimingClass::Jalr:
    case TimingClass::FenceI: return PowerClass::Branch;
    case TimingClass::Csr: return PowerClass::Csr;
    case TimingClass::System: return PowerClass::Alu; // ecall, ebreak, mret override: Branch
    case TimingClass::Mac: return PowerClass::Mac;    // p.mulsN overrides: Mul
    case TimingClass::Simd: return PowerClass::Simd;  // the dot products override: SimdDot
    case TimingClass::HwLoop: return PowerClass::HwLoop;
    case TimingClass::Count: break;
    }
    return PowerClass::Count;
}

struct InsnSpec {
    std::string_view name;
    uint32_t match;
    uint32_t mask;
    Fmt fmt;
    Print print;
    ExecFn exec;
    TimingClass timing;
    uint8_t constraints = kNoConstraint;
    PowerClass power = default_power_class(timing); ///< for the power model; timing never reads it

    bool compressed() const { return (match & 3) != 3; }
    bool matches(uint32_t bits) const { return (bits & mask) == match; }
};

/// Every instruction the cores know, in table order: RV32 first, then Xpulpv2 / Xgap8.
std::span<const InsnSpec> isa_table();
/// The two parts of isa_table().
std::span<const InsnSpec> rv32_insns();
std::span<const InsnSpec> xpulp_insns();

} // namespace gap8
