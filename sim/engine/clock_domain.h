#pragma once
// A clock domain converts its own cycle numbers to global time and back. Its
// frequency can change at run time: cycles already elapsed keep their times and
// the new period applies from the change on.
#include <cstdint>
#include <string>

#include "sim/engine/time.h"

namespace gap8 {

class ClockDomain {
  public:
    ClockDomain(std::string name, uint64_t frequency_hz);

    const std::string& name() const { return name_; }
    uint64_t frequency_hz() const { return frequency_hz_; }

    /// Global time at which cycle `cycle` of this domain starts.
    TimePs time_of_cycle(uint64_t cycle) const;
    /// The first cycle that starts at or after `time`.
    uint64_t cycle_at(TimePs time) const;

    /// Changes the frequency from the first cycle at or after `now` on.
    void set_frequency(uint64_t frequency_hz, TimePs now);

  private:
    std::string name_;
    uint64_t frequency_hz_;
    uint64_t base_cycle_ = 0; ///< cycle at which the current frequency took effect
    TimePs base_time_ = 0;    ///< its start time
};

} // namespace gap8
