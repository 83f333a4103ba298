#include "sim/periph/gpio.h"

#include <gap8/regs.h>

namespace gap8 {

bool Gpio::access(MemRequest& r) {
    uint32_t* reg = nullptr;
    switch (r.offset) {
    case GAP8_GPIO_PADDIR_OFFSET: reg = &paddir_; break;
    case GAP8_GPIO_PADIN_OFFSET: reg = &padin_; break;
    case GAP8_GPIO_PADOUT_OFFSET: reg = &padout_; break;
    default: return false;
    }
    if (!r.is_write) {
        r.data = *reg;
        return true;
    }
    if (reg == &padin_) return true; // input levels are driven from outside
    const bool changed = reg == &padout_ && r.data != padout_;
    *reg = r.data;
    if (changed) {
        changes_.push_back({r.time_ps, r.data});
        if (observer_) observer_(changes_.back());
        for (const Observer& o : more_observers_)
            o(changes_.back());
    }
    return true;
}

} // namespace gap8
