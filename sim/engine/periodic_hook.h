#pragma once
// A time hook that fires every `period` of simulated time, counted from when it last fired
// (the progress line). Off the hot path: it runs once per scheduler round at most.
#include <functional>

#include "sim/engine/clocked.h"

namespace gap8 {

class PeriodicHook : public TimeHook {
  public:
    using Action = std::function<void(TimePs now)>;

    void set_action(Action action) { action_ = std::move(action); }
    /// First call at `first`, then `period` after each call.
    void arm(TimePs first, TimePs period) {
        next_ = first;
        period_ = period;
        armed_ = true;
    }
    bool armed() const { return armed_; }

    TimePs next_time() const override { return next_; }
    void fire(TimePs now) override {
        if (action_) action_(now);
        next_ = now + period_;
    }

  private:
    Action action_;
    TimePs next_ = kTimeNever;
    TimePs period_ = 0;
    bool armed_ = false;
};

} // namespace gap8
