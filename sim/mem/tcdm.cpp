#include "sim/mem/tcdm.h"

#include <bit>
#include <stdexcept>

namespace gap8 {

Tcdm::Tcdm(Ram& ram, uint32_t banks) : ram_(ram), bank_mask_(banks - 1), banks_(banks) {
    if (banks == 0 || !std::has_single_bit(banks))
        throw std::invalid_argument("TCDM banks must be a power of two");
}

uint64_t Tcdm::access_slow(Bank& b, uint64_t cycle) {
    if (b.calendar.forgotten(cycle)) return cycle; // older than anything remembered: no conflict known
    uint64_t served = cycle;
    for (;;) {
        b.calendar.reach(served);
        if (!b.calendar.taken(served)) break;
        ++served;
    }
    b.calendar.take(served);
    if (served != cycle) {
        ++b.stats.conflicts;
        b.stats.conflict_cycles += served - cycle;
    }
    return served;
}

} // namespace gap8
