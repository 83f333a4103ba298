#include "sim/isa/mix_slots.h"

#include <stdexcept>
#include <vector>

#include "sim/isa/isa_table.h"

namespace gap8 {
namespace {

struct Slots {
    std::vector<MixSlot> slots;
    std::vector<uint8_t> of_spec;

    Slots() {
        for (unsigned t = 0; t < static_cast<unsigned>(TimingClass::Count); ++t) {
            const auto timing = static_cast<TimingClass>(t);
            slots.push_back({timing, default_power_class(timing)});
        }
        for (const InsnSpec& s : isa_table()) {
            std::size_t i = 0;
            while (i < slots.size() && (slots[i].timing != s.timing || slots[i].power != s.power))
                ++i;
            if (i == slots.size()) slots.push_back({s.timing, s.power});
            of_spec.push_back(static_cast<uint8_t>(i));
        }
        if (slots.size() > kMaxMixSlots)
            throw std::logic_error("instruction table: more (timing, power) pairs than kMaxMixSlots");
    }
};

const Slots& all() {
    static const Slots s;
    return s;
}

} // namespace

std::span<const MixSlot> mix_slots() { return all().slots; }

uint8_t mix_slot_of(uint16_t spec, TimingClass timing) {
    const std::vector<uint8_t>& of = all().of_spec;
    return spec < of.size() ? of[spec] : static_cast<uint8_t>(timing); // not in the table: illegal
}

} // namespace gap8
