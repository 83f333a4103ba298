#pragma once
// A set-associative instruction cache with LRU replacement: it models timing
// only (the decoded-instruction cache holds the contents). A line remembers when its
// refill completes, so a core that wants a line another core is still refilling (the
// shared cluster cache) waits for the rest of that refill.
#include <cstdint>
#include <vector>

#include "platform/gap8/params.h"

namespace gap8 {

class Icache {
  public:
    explicit Icache(const IcacheParams& params);

    uint32_t line_shift() const { return line_shift_; }
    /// Looks up the line holding `addr` at cycle `now` of the requester; returns the stall
    /// cycles: 0 on a hit, the refill latency on a miss, the rest of the refill on a hit on a
    /// line still being refilled (counted as a hit).
    uint32_t access(uint32_t addr, uint64_t now = 0);
    /// Whether the last access() was a miss.
    bool last_was_miss() const { return last_miss_; }
    void flush();

    uint64_t hits() const { return hits_; }
    uint64_t misses() const { return misses_; }

  private:
    static constexpr uint32_t kValid = 0x80000000u; ///< line numbers use at most 31 bits (lines >= 2 B)
    IcacheParams params_;
    uint32_t line_shift_ = 4;
    uint32_t sets_ = 1;
    std::vector<uint32_t> tags_;  ///< sets_ * ways line numbers | kValid, each set in recency order
    std::vector<uint64_t> ready_; ///< per slot of tags_: the cycle its refill completes
    uint64_t hits_ = 0, misses_ = 0;
    bool last_miss_ = false;
};

} // namespace gap8
