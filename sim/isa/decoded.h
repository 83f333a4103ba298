#pragma once
// A decoded instruction: what the table entry and the operand fields say, plus
// its timing bound at decode time. Decoded once per address and cached.
#include <cstdint>

#include "sim/isa/power_class.h"

namespace gap8 {

struct Hart;
struct Decoded;

/// Semantics: executes one instruction at `pc` and returns the next pc. No timing inside.
using ExecFn = uint32_t (*)(Hart& hart, const Decoded& insn, uint32_t pc);

/// Timing classes: the table's tag for each instruction, bound to cycles by the core's timing table.
enum class TimingClass : uint8_t {
    Alu,
    Mul,
    Mulh,
    Div,
    Load,
    Store,
    Branch,
    Jal,
    Jalr,
    Csr,
    FenceI,
    System,
    Mac,    ///< p.mac, p.msu, p.macsN, p.mulsN (Xpulpv2)
    Simd,   ///< packed SIMD pv.*, including the dot products (Xpulpv2)
    HwLoop, ///< lp.* hardware-loop set-up (Xpulpv2)
    Elw,    ///< p.elw: a load that may sleep on the event unit
    Count
};

struct Decoded {
    ExecFn exec = nullptr; ///< nullptr: not decoded yet
    int32_t imm = 0;
    uint32_t bits = 0;  ///< the raw instruction (16 or 32 bits)
    uint32_t reads = 0; ///< bit i set: reads xi (bit 0 never set)
    uint8_t rd = 0, rs1 = 0, rs2 = 0;
    uint8_t length = 4;        ///< bytes: 2 or 4
    uint8_t cycles = 1;        ///< base cost from the timing table
    uint8_t taken_extra = 0;   ///< added when a conditional branch is taken
    uint8_t counter_index = 0; ///< mix slot * 2 + compressed: the instruction-mix counter (mix_slots.h)
    TimingClass timing = TimingClass::Alu;
    uint16_t spec = 0; ///< index of the table entry
    /// What the core's timing rules need to know, bound with the timing.
    enum Flag : uint8_t {
        kDynamic = 1, ///< the slow timing path: div, mulh, jumps, CSRs, system
        kLoad = 2,    ///< rd is a load result: the next instruction may stall on it
        kControl = 4, ///< may send control elsewhere than pc + length (branches, jumps, mret)
        kMem = 8,     ///< reaches the memory system (loads, stores, p.elw): cluster cores synchronise here
        kStrict =
            16, ///< reaches a device (p.elw; or it did last time): cluster cores go in strict time order
    };
    uint8_t flags = 0;
    PowerClass power = PowerClass::Alu; ///< the table entry's power class (in the padding byte)
};
static_assert(sizeof(Decoded) == 32, "keep the decode-cache entry at 32 bytes: the hot loop indexes it");

} // namespace gap8
