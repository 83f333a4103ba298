#pragma once
// Decoding through the instruction table: operands, semantics and timing class.
#include <cstdint>

#include "sim/isa/decoded.h"
#include "sim/isa/isa_table.h"

namespace gap8 {

inline constexpr uint16_t kIllegalSpec = 0xFFFF;

/// Decodes the 16- or 32-bit instruction `bits` (16-bit when bits[1:0] != 3; the
/// upper half is then ignored). Unknown or reserved encodings decode to the
/// illegal-instruction semantics. Timing is bound later (bind_timing).
Decoded decode(uint32_t bits);

/// The table entry of a decoded instruction, or nullptr for an illegal one.
const InsnSpec* spec_of(const Decoded& insn);

/// Length in bytes of the instruction whose low halfword is `low_half`.
inline uint32_t insn_length(uint32_t low_half) { return (low_half & 3) == 3 ? 4 : 2; }

} // namespace gap8
