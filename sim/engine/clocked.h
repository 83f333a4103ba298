#pragma once
// Anything that runs on its own clock and is run by the Scheduler: the FC, the cluster's cores
// (one agent that arbitrates among its cores), later the uDMA. An agent runs back to back up to
// the safe time the scheduler gives it and hands back when it must.
#include <string_view>

#include "sim/engine/time.h"

namespace gap8 {

class Clocked {
  public:
    virtual ~Clocked() = default;

    virtual std::string_view name() const = 0;
    /// True while it has instructions to run (not asleep, off or stopped).
    virtual bool running() const = 0;
    /// Its time now: a single core's current cycle (also while it sleeps: when it fell asleep);
    /// a group's earliest running member, kTimeNever when none runs.
    virtual TimePs time() const = 0;
    /// Runs until its time reaches `safe_ps` or it must hand back to the scheduler (it slept,
    /// reached a device the others must see, woke an earlier agent, faulted, the run halted).
    virtual void run_to(TimePs safe_ps) = 0;
    /// Where it stops when it catches up with another agent at `until`: not before `until`, and
    /// where stopping does not change the order of its own accesses (the cluster: an epoch boundary).
    virtual TimePs stop_point(TimePs until) const { return until; }
    /// An unhandled trap stopped it (or one of its members): the run ends.
    virtual bool faulted() const = 0;
    /// Counts the time up to `t` of what sleeps as asleep, so that every counter spans the same time;
    /// a later wake-up before `t` takes that back (a resumed run is the same as one that never stopped).
    virtual void settle(TimePs t) = 0;
};

/// Called by the Scheduler when simulated time has reached a chosen point: the progress line,
/// a power sampler, a debugger's pause.
class TimeHook {
  public:
    virtual ~TimeHook() = default;
    /// The next time it wants to be called at (kTimeNever: not now).
    virtual TimePs next_time() const = 0;
    /// Every agent has reached `now` (>= next_time()), as far as its stop point allows.
    virtual void fire(TimePs now) = 0;
};

} // namespace gap8
