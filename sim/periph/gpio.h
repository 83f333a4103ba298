#pragma once
// GPIO pads: direction, input and output levels. Output changes are logged with
// their time, for the layer markers of the power traces.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "sim/mem/device.h"

namespace gap8 {

class Gpio : public Device {
  public:
    struct Change {
        TimePs time_ps;
        uint32_t padout;
    };
    std::string_view name() const override { return "gpio"; }
    bool access(MemRequest& request) override;

    uint32_t padout() const { return padout_; }
    const std::vector<Change>& changes() const { return changes_; }
    /// Called at every change of the output levels, with its time (the run library's layer markers).
    using Observer = std::function<void(const Change&)>;
    void set_observer(Observer observer) { observer_ = std::move(observer); }
    /// Another observer, called after the one set_observer() sets (the timeline and the profile).
    void add_observer(Observer observer) { more_observers_.push_back(std::move(observer)); }

  private:
    uint32_t paddir_ = 0, padin_ = 0, padout_ = 0;
    std::vector<Change> changes_;
    Observer observer_;
    std::vector<Observer> more_observers_;
};

} // namespace gap8
