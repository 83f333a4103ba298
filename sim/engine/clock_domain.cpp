#include "sim/engine/clock_domain.h"

#include <stdexcept>

namespace gap8 {

ClockDomain::ClockDomain(std::string name, uint64_t frequency_hz)
    : name_(std::move(name)), frequency_hz_(frequency_hz) {
    if (frequency_hz == 0) throw std::invalid_argument("clock domain " + name_ + ": frequency must be > 0");
}

TimePs ClockDomain::time_of_cycle(uint64_t cycle) const {
    // 128-bit product: cycles * 1e12 overflows 64 bits after ~18 s of simulated time.
    unsigned __int128 elapsed = static_cast<unsigned __int128>(cycle - base_cycle_) * kPsPerSecond;
    return base_time_ + static_cast<TimePs>(elapsed / frequency_hz_);
}

uint64_t ClockDomain::cycle_at(TimePs time) const {
    if (time <= base_time_) return base_cycle_;
    unsigned __int128 num = static_cast<unsigned __int128>(time - base_time_) * frequency_hz_;
    // ceil(num / 1e12) is exact: floor(c * 1e12 / f) >= t - base  <=>  c >= (t - base) * f / 1e12.
    return base_cycle_ + static_cast<uint64_t>((num + kPsPerSecond - 1) / kPsPerSecond);
}

void ClockDomain::set_frequency(uint64_t frequency_hz, TimePs now) {
    if (frequency_hz == 0) throw std::invalid_argument("clock domain " + name_ + ": frequency must be > 0");
    uint64_t cycle = cycle_at(now);
    base_time_ = time_of_cycle(cycle);
    base_cycle_ = cycle;
    frequency_hz_ = frequency_hz;
}

} // namespace gap8
