#pragma once
// The cluster's tightly-coupled data memory: one RAM, word-interleaved over banks
// (bank = (offset >> 2) % banks). Each bank serves one access per cycle; a request
// to a bank that is taken in that cycle waits for the next free one (gap8.md A2, C2).
// A bank keeps a calendar of the cycles it is taken (cycle_calendar.h), so that requesters that are not
// processed in time order (the DMA books a burst ahead) still serialise correctly.
#include <cstdint>
#include <vector>

#include "sim/mem/cycle_calendar.h"
#include "sim/mem/ram.h"

namespace gap8 {

class Tcdm {
  public:
    /// How much of the past and future a bank remembers, in cycles.
    static constexpr uint32_t kWindowCycles = 256;

    struct BankStats {
        uint64_t accesses = 0;
        uint64_t conflicts = 0;       ///< accesses that had to wait
        uint64_t conflict_cycles = 0; ///< cycles they waited
    };

    Tcdm(Ram& ram, uint32_t banks);

    Ram& ram() { return ram_; }
    uint32_t banks() const { return static_cast<uint32_t>(banks_.size()); }
    uint32_t bank_of(uint32_t offset) const { return (offset >> 2) & bank_mask_; }

    /// Books one access (at most a word) to the bank of `offset`, wanted at `cycle`; returns
    /// the cycle it is served in (>= cycle). Inline for the common case, a free cycle in the bank's
    /// window; a conflict, or a cycle outside the window, takes the out-of-line path.
    uint64_t access(uint32_t offset, uint64_t cycle) {
        Bank& b = banks_[bank_of(offset)];
        ++b.stats.accesses;
        if (b.calendar.try_take(cycle)) [[likely]]
            return cycle;
        return access_slow(b, cycle);
    }

    const BankStats& bank_stats(uint32_t bank) const { return banks_[bank].stats; }

  private:
    struct Bank {
        CycleCalendar<kWindowCycles> calendar;
        BankStats stats;
    };

    /// access() when the wanted cycle is taken or outside the window (the access is counted).
    uint64_t access_slow(Bank& bank, uint64_t cycle);

    Ram& ram_;
    uint32_t bank_mask_;
    std::vector<Bank> banks_;
};

} // namespace gap8
