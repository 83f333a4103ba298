#pragma once
// One core that runs on its own clock domain as a scheduler agent (the FC): it runs in batches up
// to the safe time, sleeps when a device asks it to, and is woken through wake().
#include <algorithm>
#include <cstdint>
#include <string_view>

#include "sim/core/ri5cy_core.h"
#include "sim/engine/clock_domain.h"
#include "sim/engine/clocked.h"

namespace gap8 {

class CoreAgent : public Clocked {
  public:
    CoreAgent(Ri5cyCore& core, const ClockDomain& domain) : core_(core), domain_(domain) {}

    std::string_view name() const override { return core_.name(); }
    bool running() const override { return !sleeping_ && !core_.fault(); }
    TimePs time() const override { return domain_.time_of_cycle(core_.awake_cycles()); }
    void run_to(TimePs safe_ps) override {
        // At least one instruction per call, so that a safe time of now still makes progress.
        const uint64_t cycles = core_.hart().cycles;
        const uint64_t limit =
            safe_ps == kTimeNever ? ~uint64_t{0} : std::max(domain_.cycle_at(safe_ps), cycles + 1);
        if (core_.run(limit) == Ri5cyCore::Stop::Sleep) sleeping_ = true;
    }
    bool faulted() const override { return core_.fault().has_value(); }
    void settle(TimePs t) override {
        if (sleeping_) core_.settle_sleep(domain_.cycle_at(t));
    }

    bool sleeping() const { return sleeping_; }
    /// Resumes the core if it sleeps (the load that slept returns `value`); false if it was awake.
    bool wake(uint64_t cycle, uint32_t value) {
        if (!sleeping_) return false;
        core_.wake(cycle, value);
        sleeping_ = false;
        return true;
    }

  private:
    Ri5cyCore& core_;
    const ClockDomain& domain_;
    bool sleeping_ = false;
};

} // namespace gap8
