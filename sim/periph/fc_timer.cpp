#include "sim/periph/fc_timer.h"

#include <gap8/regs.h>

namespace gap8 {

uint64_t FcTimer::count_at(TimePs t) const {
    if (!(cfg_lo_ & GAP8_TIMER_CFG_ENABLE_BIT)) return base_count_;
    return base_count_ + (domain_.cycle_at(t) - base_cycle_);
}

bool FcTimer::access(MemRequest& r) {
    uint64_t now = count_at(r.time_ps);
    switch (r.offset) {
    case GAP8_TIMER_CFG_LO_OFFSET:
        if (!r.is_write) {
            r.data = cfg_lo_;
            return true;
        }
        base_count_ = (r.data & GAP8_TIMER_CFG_RESET_BIT) ? 0 : now;
        base_cycle_ = domain_.cycle_at(r.time_ps);
        cfg_lo_ = r.data & ~GAP8_TIMER_CFG_RESET_BIT; // reset is a pulse
        return true;
    case GAP8_TIMER_CFG_HI_OFFSET:
        if (!r.is_write) r.data = 0;
        return true;
    case GAP8_TIMER_CNT_LO_OFFSET:
    case GAP8_TIMER_CNT_HI_OFFSET:
        if (r.is_write) {
            uint64_t v = r.offset == GAP8_TIMER_CNT_LO_OFFSET
                             ? (now & ~0xFFFFFFFFull) | r.data
                             : (uint64_t(r.data) << 32) | (now & 0xFFFFFFFFull);
            base_count_ = v;
            base_cycle_ = domain_.cycle_at(r.time_ps);
        } else {
            r.data = r.offset == GAP8_TIMER_CNT_LO_OFFSET ? uint32_t(now) : uint32_t(now >> 32);
        }
        return true;
    default: return false;
    }
}

} // namespace gap8
