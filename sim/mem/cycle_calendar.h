#pragma once
// A calendar of the cycles a resource is taken in: a bitmap over a sliding window of cycles. Requesters
// that are not simulated in time order (the DMA books a burst ahead, cores run within the lookahead) still
// serialise in time order. Used by each TCDM bank (tcdm.h) and by the SoC bridge's port (soc_bridge.h).
#include <array>
#include <cstdint>

namespace gap8 {

template <uint32_t WindowCycles>
class CycleCalendar {
    static_assert(WindowCycles % 64 == 0 && WindowCycles >= 128, "the window is whole words of 64 cycles");

  public:
    /// Older than anything remembered: no booking is known there.
    bool forgotten(uint64_t cycle) const { return cycle < base_; }
    /// The first remembered cycle.
    uint64_t base() const { return base_; }
    /// Slides the window, if `cycle` is beyond it, so that `cycle` is in its upper half; what falls out of
    /// the lower end is forgotten (those cycles are long past for every requester).
    void reach(uint64_t cycle) {
        if (cycle < base_ + WindowCycles) return;
        constexpr uint64_t kWords = WindowCycles / 64;
        const uint64_t new_base = (cycle - WindowCycles / 2) & ~uint64_t{63};
        const uint64_t shift_words = (new_base - base_) / 64;
        for (uint64_t w = 0; w < kWords; ++w)
            bits_[w] = w + shift_words < kWords ? bits_[w + shift_words] : 0;
        base_ = new_base;
    }
    /// `cycle` must be in the window (not forgotten, reached).
    bool taken(uint64_t cycle) const {
        const uint64_t i = cycle - base_;
        return (bits_[i / 64] >> (i % 64)) & 1;
    }
    /// Takes `cycle` if it is in the window and free, and says so; otherwise changes nothing (the
    /// caller falls back on forgotten(), reach(), taken() and take()). One range check and one bit.
    bool try_take(uint64_t cycle) {
        const uint64_t i = cycle - base_; // wraps for a forgotten cycle: out of the window too
        if (i >= WindowCycles) return false;
        uint64_t& word = bits_[i / 64];
        const uint64_t bit = uint64_t{1} << (i % 64);
        if (word & bit) return false;
        word |= bit;
        return true;
    }
    void take(uint64_t cycle) {
        const uint64_t i = cycle - base_;
        bits_[i / 64] |= uint64_t{1} << (i % 64);
    }

  private:
    uint64_t base_ = 0; ///< cycle of bit 0
    std::array<uint64_t, WindowCycles / 64> bits_{};
};

} // namespace gap8
