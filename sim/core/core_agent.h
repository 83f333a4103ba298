#pragma once
// One core that runs on its own clock domain as a scheduler agent (the FC): it runs in batches up
// to the safe time, sleeps when a device asks it to, and is woken through wake().
#include <algorithm>
#include <cstdint>
#include <string_view>

#include "sim/core/core_activity.h"
#include "sim/core/ri5cy_core.h"
#include "sim/engine/clock_domain.h"
#include "sim/engine/clocked.h"

namespace gap8 {

class CoreAgent : public Clocked {
  public:
    /// The core runs from reset (cycle 0).
    CoreAgent(Ri5cyCore& core, const ClockDomain& domain) : core_(core), domain_(domain) {
        life_.state = CoreLife::State::Running;
    }
    CoreAgent(const CoreAgent&) = delete; // the probe points into it

    std::string_view name() const override { return core_.name(); }
    bool running() const override { return !sleeping() && !core_.fault(); }
    TimePs time() const override { return domain_.time_of_cycle(core_.awake_cycles()); }
    void run_to(TimePs safe_ps) override {
        // At least one instruction per call, so that a safe time of now still makes progress.
        const uint64_t cycles = core_.hart().cycles;
        const uint64_t limit =
            safe_ps == kTimeNever ? ~uint64_t{0} : std::max(domain_.cycle_at(safe_ps), cycles + 1);
        const Ri5cyCore::Stop stop = core_.run(limit);
        if (stop == Ri5cyCore::Stop::Sleep) life_.state = CoreLife::State::Sleeping;
        if (stop == Ri5cyCore::Stop::Fault) life_.state = CoreLife::State::Stopped;
    }
    bool faulted() const override { return core_.fault().has_value(); }
    void settle(TimePs t) override {
        if (sleeping()) core_.settle_sleep(domain_.cycle_at(t));
    }

    bool sleeping() const { return life_.state == CoreLife::State::Sleeping; }
    /// What the registry's computed counters of this core read.
    const CoreProbe& probe() const { return probe_; }
    /// Resumes the core if it sleeps (the load that slept returns `value`); false if it was awake.
    bool wake(uint64_t cycle, uint32_t value) {
        if (!sleeping()) return false;
        core_.wake(cycle, value);
        life_.state = CoreLife::State::Running;
        return true;
    }

  private:
    Ri5cyCore& core_;
    const ClockDomain& domain_;
    CoreLife life_;
    CoreProbe probe_{.core = &core_, .domain = &domain_, .life = &life_};
};

} // namespace gap8
