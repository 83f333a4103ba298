#include "sim/mem/icache.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace gap8 {

Icache::Icache(const IcacheParams& p) : params_(p) {
    if (!std::has_single_bit(p.line_bytes) || !std::has_single_bit(p.ways) ||
        p.size_bytes % (p.line_bytes * p.ways))
        throw std::invalid_argument("icache: line_bytes and ways must be powers of two dividing size_bytes");
    line_shift_ = static_cast<uint32_t>(std::countr_zero(p.line_bytes));
    sets_ = p.size_bytes / (p.line_bytes * p.ways);
    if (!std::has_single_bit(sets_))
        throw std::invalid_argument("icache: the number of sets must be a power of two");
    tags_.assign(size_t(sets_) * p.ways, 0);
    ready_.assign(tags_.size(), 0);
}

namespace {
/// The rest of a refill that completes at `ready`, seen at `now` (at most a whole refill).
uint32_t wait_for(uint64_t ready, uint64_t now, uint32_t refill) {
    return ready > now ? static_cast<uint32_t>(std::min<uint64_t>(ready - now, refill)) : 0;
}
} // namespace

uint32_t Icache::access(uint32_t addr, uint64_t now) {
    last_miss_ = false;
    if (!params_.enabled) return 0;
    const uint32_t refill = params_.refill_latency_cycles;
    uint32_t tag = (addr >> line_shift_) | kValid;
    // Ways are kept in recency order (set[0] most recent), so a hit on the line
    // used last, the common case, costs one compare; LRU evicts the last way.
    const size_t base = size_t((addr >> line_shift_) & (sets_ - 1)) * params_.ways;
    uint32_t* set = &tags_[base];
    uint64_t* ready = &ready_[base];
    if (set[0] == tag) {
        ++hits_;
        return wait_for(ready[0], now, refill);
    }
    uint32_t w = 1;
    while (w < params_.ways && set[w] != tag)
        ++w;
    bool hit = w < params_.ways;
    if (!hit) w = params_.ways - 1;
    const uint64_t line_ready = hit ? ready[w] : now + refill;
    for (; w > 0; --w) {
        set[w] = set[w - 1];
        ready[w] = ready[w - 1];
    }
    set[0] = tag;
    ready[0] = line_ready;
    if (hit) {
        ++hits_;
        return wait_for(line_ready, now, refill);
    }
    ++misses_;
    last_miss_ = true;
    return refill;
}

void Icache::flush() {
    for (uint32_t& t : tags_)
        t = 0;
}

} // namespace gap8
