#pragma once
// The FC timer, low 32-bit counter: counts FC clock cycles while enabled. The
// count is computed from the time of each access, so nothing ticks.
#include <cstdint>

#include "sim/engine/clock_domain.h"
#include "sim/mem/device.h"

namespace gap8 {

class FcTimer : public Device {
  public:
    explicit FcTimer(const ClockDomain& domain) : domain_(domain) {}
    std::string_view name() const override { return "fc_timer"; }
    bool access(MemRequest& request) override;

  private:
    uint64_t count_at(TimePs t) const;

    const ClockDomain& domain_;
    uint32_t cfg_lo_ = 0;
    uint64_t base_count_ = 0; ///< count when it was last started or reset
    uint64_t base_cycle_ = 0; ///< FC cycle at that moment
};

} // namespace gap8
