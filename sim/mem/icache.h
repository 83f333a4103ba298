#pragma once
// A set-associative instruction cache with LRU replacement: it models timing
// only (the decoded-instruction cache holds the contents). A line remembers when its
// refill completes, so a core that wants a line another core is still refilling (the
// shared cluster cache) waits for the rest of that refill. A refill costs refill_latency_cycles, or,
// for a cache whose memory is in another clock domain (the cluster's, refilled from L2), the round
// trip of a line through the SoC bridge (soc_bridge.h), asked at each miss.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/mem/icache_params.h"
#include "sim/mem/soc_bridge.h"

namespace gap8 {

class Icache {
  public:
    explicit Icache(const IcacheParams& params);

    uint32_t line_shift() const { return line_shift_; }

    struct Lookup {
        uint32_t stall_cycles; ///< 0 on a hit, the refill on a miss, the rest of a refill in progress
        bool miss;
    };
    /// Looks up the line holding `addr` at cycle `now` of the requester. A hit on a line still
    /// being refilled (by another core) counts as a hit and waits for the rest of the refill.
    Lookup access(uint32_t addr, uint64_t now) {
        const uint32_t line = addr >> line_shift_;
        const size_t slot = size_t(line & (sets_ - 1)) << ways_shift_;
        // Ways are kept in recency order (slot 0 most recent): a hit on the line used last, the
        // common case, is this one compare.
        if (tags_[slot] == (line | kValid) && params_.enabled) [[likely]] {
            ++hits_;
            return {wait_for(ready_[slot], now), false};
        }
        return access_slow(line, slot, now);
    }
    /// access() of `line` (an address >> line_shift()) in its common case, inline: the line is the most
    /// recent of its set and its refill is complete at `now`. Then it counts the hit and returns true (no
    /// stall; nothing else changes); else false, and nothing changed: call access().
    bool hit_ready(uint32_t line, uint64_t now) {
        const size_t slot = size_t(line & (sets_ - 1)) << ways_shift_;
        if (tags_[slot] == (line | kValid) && ready_[slot] <= now && params_.enabled) [[likely]] {
            ++hits_;
            return true;
        }
        return false;
    }
    void flush();
    /// Refills go through `bridge` to a target of `latency_soc_cycles` instead of costing
    /// refill_latency_cycles.
    void refill_through(SocBridge* bridge, uint32_t latency_soc_cycles) {
        bridge_ = bridge;
        bridge_latency_soc_cycles_ = latency_soc_cycles;
    }

    uint64_t hits() const { return hits_; }
    uint64_t misses() const { return misses_; }
    const uint64_t* hits_counter() const { return &hits_; }
    const uint64_t* misses_counter() const { return &misses_; }

  private:
    Lookup access_slow(uint32_t line, size_t slot, uint64_t now);
    /// The rest of a refill that completes at `ready`, seen at `now` (at most the longest refill).
    uint32_t wait_for(uint64_t ready, uint64_t now) const {
        return ready > now ? static_cast<uint32_t>(std::min<uint64_t>(ready - now, longest_refill_cycles_))
                           : 0;
    }
    /// Cycles the refill of a line missed at `now` takes.
    uint32_t refill_cycles(uint64_t now);

    static constexpr uint32_t kValid = 0x80000000u; ///< line numbers use at most 31 bits (lines >= 2 B)
    IcacheParams params_;
    uint32_t line_shift_ = 4;
    uint32_t sets_ = 1;
    uint32_t ways_shift_ = 0;     ///< log2(ways)
    std::vector<uint32_t> tags_;  ///< sets_ * ways line numbers | kValid, each set in recency order
    std::vector<uint64_t> ready_; ///< per slot of tags_: the cycle its refill completes
    uint64_t hits_ = 0, misses_ = 0;
    SocBridge* bridge_ = nullptr;
    uint32_t bridge_latency_soc_cycles_ = 0;
    uint64_t longest_refill_cycles_ =
        0; ///< the longest refill so far (refill_latency_cycles without a bridge)
};

} // namespace gap8
