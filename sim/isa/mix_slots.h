#pragma once
// The instruction-mix counters of a core: one per (timing class, power class) pair that the
// instruction table uses, so that one increment per instruction counts both views. Decoded's
// counter_index is slot * 2 + (1 if compressed).
#include <cstddef>
#include <cstdint>
#include <span>

#include "sim/isa/decoded.h"
#include "sim/isa/power_class.h"

namespace gap8 {

inline constexpr std::size_t kMaxMixSlots = 32;

struct MixSlot {
    TimingClass timing;
    PowerClass power;
};

/// The pairs: first each timing class with its default power class (in TimingClass order), then the
/// other pairs the table uses, in table order.
std::span<const MixSlot> mix_slots();
/// The slot of table entry `spec` (Decoded::spec); an illegal instruction's (no entry): its timing
/// class's default slot.
uint8_t mix_slot_of(uint16_t spec, TimingClass timing);

} // namespace gap8
