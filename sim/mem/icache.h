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
    struct Way {
        uint32_t line = 0;
        bool valid = false;
        uint64_t last_use = 0;
    };
    IcacheParams params_;
    uint32_t line_shift_ = 4;
    uint32_t sets_ = 1;
    std::vector<Way> ways_; ///< sets_ * params_.ways
    uint64_t clock_ = 0;
    uint64_t hits_ = 0, misses_ = 0;
};

} // namespace gap8
