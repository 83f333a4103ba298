#include "sim/core/decode_cache.h"

#include <algorithm>
#include <stdexcept>

namespace gap8 {

DecodeCache::DecodeCache(uint32_t size_bytes)
    : size_bytes_(size_bytes), slots_(std::make_unique<Decoded[]>(size_bytes / 2 + 1)) {}

DecodeCache& DecodeCache::of(Ram& ram) {
    if (!ram.code_observer()) ram.set_code_observer(std::make_unique<DecodeCache>(ram.size_bytes()));
    // Only the decode cache observes a RAM's code; the check is off the hot path.
    auto* cache = dynamic_cast<DecodeCache*>(ram.code_observer());
    if (!cache)
        throw std::logic_error("RAM " + ram.name() + " has a code observer that is not a decode cache");
    return *cache;
}

void DecodeCache::invalidate_code(uint32_t offset, uint32_t len) {
    // A 32-bit instruction that starts one halfword before `offset` overlaps it too.
    uint32_t first = offset >= 2 ? (offset - 2) >> 1 : 0;
    uint32_t last = std::min<uint32_t>((offset + len - 1) >> 1, size_bytes_ / 2);
    for (uint32_t i = first; i <= last; ++i)
        slots_[i].exec = nullptr;
}

} // namespace gap8
