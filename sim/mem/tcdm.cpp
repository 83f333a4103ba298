#include "sim/mem/tcdm.h"

#include <bit>
#include <stdexcept>

namespace gap8 {

Tcdm::Tcdm(Ram& ram, uint32_t banks) : ram_(ram), bank_mask_(banks - 1), banks_(banks) {
    if (banks == 0 || !std::has_single_bit(banks)) throw std::invalid_argument("TCDM banks must be a power of two");
}

bool Tcdm::is_taken(const Bank& b, uint64_t cycle) {
    uint64_t i = cycle - b.base;
    return (b.taken[i / 64] >> (i % 64)) & 1;
}

void Tcdm::take(Bank& b, uint64_t cycle) {
    uint64_t i = cycle - b.base;
    b.taken[i / 64] |= uint64_t{1} << (i % 64);
}

// Moves the window so that `cycle` is in its upper half; what falls out of the
// lower end is forgotten (those cycles are long past for every requester).
void Tcdm::slide(Bank& b, uint64_t cycle) {
    constexpr uint64_t kWords = kWindowCycles / 64;
    uint64_t new_base = (cycle - kWindowCycles / 2) & ~uint64_t{63};
    uint64_t shift_words = (new_base - b.base) / 64;
    for (uint64_t w = 0; w < kWords; ++w)
        b.taken[w] = w + shift_words < kWords ? b.taken[w + shift_words] : 0;
    b.base = new_base;
}

uint64_t Tcdm::access(uint32_t offset, uint64_t cycle) {
    Bank& b = banks_[bank_of(offset)];
    ++b.stats.accesses;
    if (cycle < b.base) return cycle; // older than anything remembered: no conflict known
    uint64_t served = cycle;
    for (;;) {
        if (served >= b.base + kWindowCycles) slide(b, served);
        if (!is_taken(b, served)) break;
        ++served;
    }
    take(b, served);
    if (served != cycle) {
        ++b.stats.conflicts;
        b.stats.conflict_cycles += served - cycle;
    }
    return served;
}

} // namespace gap8
