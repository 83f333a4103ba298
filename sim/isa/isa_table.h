#pragma once
// The instruction table: the single source for the decoder, the disassembler and
// the encoding-overlap test. One line per instruction: its mnemonic, match and
// mask, how its operands are laid out, how it prints, its semantics and its
// timing class.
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
};

/// Operand constraints of reserved encodings (the decoder reports them illegal).
enum Constraint : uint8_t {
    kNoConstraint = 0,
    kRdNonZero = 1,
    kRs1NonZero = 2,
    kImmNonZero = 4,
};

struct InsnSpec {
    std::string_view name;
    uint32_t match;
    uint32_t mask;
    Fmt fmt;
    Print print;
    ExecFn exec;
    TimingClass timing;
    uint8_t constraints = kNoConstraint;

    bool compressed() const { return (match & 3) != 3; }
    bool matches(uint32_t bits) const { return (bits & mask) == match; }
};

/// Every instruction the cores know, in table order.
std::span<const InsnSpec> isa_table();

} // namespace gap8
