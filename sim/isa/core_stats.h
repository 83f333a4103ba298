#pragma once
// What one core did: instructions by timing and power class, and where the extra cycles went.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "sim/isa/decoded.h"
#include "sim/isa/mix_slots.h"

namespace gap8 {

struct CoreStats {
    /// Executed instructions, indexed by mix slot * 2 + (1 if compressed) (mix_slots.h).
    std::array<uint64_t, kMaxMixSlots * 2> mix{};
    uint64_t load_use_stall_cycles = 0;
    uint64_t jalr_dependency_stall_cycles = 0;
    uint64_t branches_taken = 0;
    uint64_t branch_taken_stall_cycles = 0;     ///< cycles beyond 1 for taken branches
    uint64_t jump_stall_cycles = 0;             ///< cycles beyond 1 for jal/jalr
    uint64_t muldiv_stall_cycles = 0;           ///< cycles beyond 1 for mulh*, div*, rem*
    uint64_t csr_stall_cycles = 0;              ///< cycles beyond 1 for CSR, fence.i and system instructions
    uint64_t unaligned_target_stall_cycles = 0; ///< control went to a split 32-bit instruction
    uint64_t trap_entry_cycles = 0;             ///< pipeline refill when a trap goes to mtvec
    uint64_t icache_misses = 0;
    uint64_t icache_stall_cycles = 0;
    uint64_t traps = 0;
    uint64_t sleep_cycles = 0;     ///< clock-gated, waiting on the event unit (p.elw and other waits)
    uint64_t elw_extra_cycles = 0; ///< p.elw's cycle beyond a load's
    uint64_t sleeps = 0;

    uint64_t instructions() const {
        uint64_t n = 0;
        for (uint64_t v : mix)
            n += v;
        return n;
    }
    uint64_t of_class(TimingClass c) const {
        uint64_t n = 0;
        const std::span<const MixSlot> slots = mix_slots();
        for (std::size_t i = 0; i < slots.size(); ++i)
            if (slots[i].timing == c) n += mix[i * 2] + mix[i * 2 + 1];
        return n;
    }
    uint64_t of_power_class(PowerClass c) const {
        uint64_t n = 0;
        const std::span<const MixSlot> slots = mix_slots();
        for (std::size_t i = 0; i < slots.size(); ++i)
            if (slots[i].power == c) n += mix[i * 2] + mix[i * 2 + 1];
        return n;
    }
    uint64_t compressed() const {
        uint64_t n = 0;
        for (std::size_t i = 1; i < mix.size(); i += 2)
            n += mix[i];
        return n;
    }
};

} // namespace gap8
