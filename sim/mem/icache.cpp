#include "sim/mem/icache.h"

#include <bit>
#include <stdexcept>

namespace gap8 {

Icache::Icache(const IcacheParams& p) : params_(p) {
    if (!std::has_single_bit(p.line_bytes) || !std::has_single_bit(p.ways) || p.size_bytes % (p.line_bytes * p.ways))
        throw std::invalid_argument("icache: line_bytes and ways must be powers of two dividing size_bytes");
    line_shift_ = static_cast<uint32_t>(std::countr_zero(p.line_bytes));
    sets_ = p.size_bytes / (p.line_bytes * p.ways);
    ways_.assign(size_t(sets_) * p.ways, Way{});
}

uint32_t Icache::access(uint32_t addr) {
    if (!params_.enabled) return 0;
    uint32_t line = addr >> line_shift_;
    Way* set = &ways_[size_t(line % sets_) * params_.ways];
    ++clock_;
    Way* victim = set;
    for (uint32_t w = 0; w < params_.ways; ++w) {
        if (set[w].valid && set[w].line == line) {
            set[w].last_use = clock_;
            ++hits_;
            return 0;
        }
        if (victim->valid && (!set[w].valid || set[w].last_use < victim->last_use)) victim = &set[w];
    }
    *victim = Way{line, true, clock_};
    ++misses_;
    return params_.refill_latency_cycles;
}

void Icache::flush() {
    for (Way& w : ways_) w.valid = false;
}

} // namespace gap8
