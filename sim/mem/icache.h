#pragma once
// A set-associative instruction cache with LRU replacement: it models timing
// only (the decoded-instruction cache holds the contents).
#include <cstdint>
#include <vector>

#include "platform/gap8/params.h"

namespace gap8 {

class Icache {
  public:
    explicit Icache(const IcacheParams& params);

    uint32_t line_shift() const { return line_shift_; }
    /// Looks up the line holding `addr`; returns the stall cycles (0 on a hit).
    uint32_t access(uint32_t addr);
    void flush();

    uint64_t hits() const { return hits_; }
    uint64_t misses() const { return misses_; }

  private:
    static constexpr uint32_t kValid = 0x80000000u; ///< line numbers use at most 31 bits (lines >= 2 B)
    IcacheParams params_;
    uint32_t line_shift_ = 4;
    uint32_t sets_ = 1;
    std::vector<uint32_t> tags_; ///< sets_ * ways line numbers | kValid, each set in recency order
    uint64_t hits_ = 0, misses_ = 0;
};

} // namespace gap8
