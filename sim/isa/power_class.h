#pragma once
// Power classes: what part of the core an instruction exercises, the instruction table's tag for the
// activity-based power model (issue 9), next to its timing class. Timing never reads it.
#include <cstdint>

namespace gap8 {

/// The power classes. Choices where the timing class does not say it (isa_table.h default_power_class):
/// jumps (jal, jalr, c.j, c.jr, ...) and the trap instructions (ecall, ebreak, mret) are Branch, as they
/// redirect fetch; fence.i too (RI5CY carries it out as a jump to pc + 4); fence and wfi are Alu (no
/// data path beyond the pipeline; wfi's sleep is time in a state, not instruction energy); mulh* and
/// p.mulsN are Mul (a multiply, no accumulate); p.elw is Load; the pv.dot* / pv.sdot* dot products are
/// SimdDot, every other pv.* is Simd.
enum class PowerClass : uint8_t {
    Alu,
    Mul,     ///< mul, mulh*, p.mulsN
    Div,     ///< div, divu, rem, remu
    Load,    ///< every load, post-increment and register-offset forms, p.elw
    Store,   ///< every store
    Branch,  ///< conditional branches, jumps, ecall / ebreak / mret, fence.i
    Mac,     ///< p.mac, p.msu, p.macsN
    SimdDot, ///< pv.dot*, pv.sdot*
    Simd,    ///< every other packed-SIMD pv.* instruction
    Csr,     ///< csrr*
    HwLoop,  ///< lp.* hardware-loop set-up
    Count
};

/// Lower-case name of a power class ("alu", "simd_dot", ...); "?" for Count.
const char* power_class_name(PowerClass c);

} // namespace gap8
