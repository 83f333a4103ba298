#include "sim/cluster/tas_alias.h"

#include <cstring>

namespace gap8 {

bool TasAlias::access(MemRequest& r) {
    if (r.offset & (r.size - 1)) return false;
    Ram& ram = tcdm_.ram();
    if (r.offset + r.size > ram.size_bytes()) return false;
    // The access is made in the requesting instruction's last cycle (as on the bus fast path).
    const uint64_t want = domain_.cycle_at(r.time_ps) - 1;
    r.latency_cycles += static_cast<uint32_t>(tcdm_.access(r.offset, want) - want);
    uint8_t* p = ram.data() + r.offset;
    if (r.is_write) {
        std::memcpy(p, &r.data, r.size);
    } else {
        uint32_t old = 0;
        std::memcpy(&old, p, r.size);
        r.data = old;
        const uint32_t all_ones = ~0u;
        std::memcpy(p, &all_ones, r.size);
    }
    ram.invalidate_code(r.offset, r.size);
    return true;
}

} // namespace gap8
