#pragma once
// The one owner of simulated time: runs every clocked agent and the engine's events, each up to a
// safe time, and calls the time hooks.
//
// One agent leads (the FC: --max-cycles is counted in its clock); the others follow. Each round the
// leader runs first, at most `run_ahead_ps` ahead of the followers while any of them has work, then
// the followers and the engine's events catch up with it in time order: an event runs when every
// follower has reached its time, a follower runs up to the next event or the leader's time (moved
// to the follower's stop point). While the leader sleeps the followers run on until a hook's time or
// the limit, or until one of them wakes the leader (preempt()). The leader sees the followers'
// effects at the end of a round (its accesses to their devices end its round), which is why it may
// only run a window ahead of them.
#include <atomic>
#include <cstdint>
#include <vector>

#include "sim/engine/clocked.h"
#include "sim/engine/engine.h"
#include "sim/engine/run_control.h"
#include "sim/engine/time.h"

namespace gap8 {

/// Why Scheduler::run() returned.
enum class StopReason : uint8_t {
    Exited,      ///< the program ended (RunControl::halted)
    Fault,       ///< an agent stopped on an unhandled trap or a request a device refused (bad DMA command)
    Deadlock,    ///< nothing runs and nothing is pending that could wake anyone
    Limit,       ///< the leader's time reached the limit (or, while it sleeps, every follower did)
    Paused,      ///< request_pause() was called: resume with run()
    Breakpoint,  ///< an agent reached a breakpoint: resume with run() (for the debugger; none set yet)
    Interrupted, ///< request_interrupt() was called (SIGINT, SIGTERM): the run should end here
};

class Scheduler {
  public:
    explicit Scheduler(RunControl& run) : run_(run) {}

    Engine& engine() { return engine_; }
    /// The agent that sets the pace (the FC). Exactly one; before any follower runs.
    void set_leader(Clocked& agent) { leader_ = &agent; }
    void add_follower(Clocked& agent) { followers_.push_back(&agent); }
    void add_hook(TimeHook& hook) { hooks_.push_back(&hook); }
    /// How far the leader may run ahead of the followers while one of them has work.
    void set_run_ahead(TimePs window_ps) { run_ahead_ps_ = window_ps; }

    /// Runs until the program exits, an agent faults, a deadlock, a pause request, or the leader's
    /// time reaches `limit_ps` (kTimeNever: no limit). Can be called again to resume.
    StopReason run(TimePs limit_ps);
    /// The followers and the events run until all have reached `until` (or preempt(), the end of
    /// the run). run() calls it each round; a test bench without a leader may call it alone.
    void catch_up(TimePs until);
    /// Time at which the last run() stopped: the leader's time, or while it sleeps the followers'.
    TimePs stop_time() const { return stop_time_; }

    /// A follower woke the leader: the running agent hands back as soon as it can.
    void preempt() { preempted_ = true; }
    bool preempted() const { return preempted_; }
    /// Asks run() to return with StopReason::Paused at the end of the current round (any thread).
    void request_pause() { pause_requested_.store(true, std::memory_order_relaxed); }
    /// Asks run() to return with StopReason::Interrupted at the end of the current round, and every later
    /// run() at once. Async-signal-safe (a lock-free atomic store): a signal handler may call it.
    void request_interrupt() noexcept { interrupt_requested_.store(true, std::memory_order_relaxed); }
    bool interrupted() const { return interrupt_requested_.load(std::memory_order_relaxed); }
    /// An agent stopped at a breakpoint: run() returns with StopReason::Breakpoint after its round.
    void breakpoint_hit() { breakpoint_ = true; }

    /// True when a follower runs or an event is pending.
    bool followers_busy();
    /// The earliest time of a running follower (kTimeNever if none runs).
    TimePs followers_time() const;
    /// The end of computation, or an agent's fault, ends the run.
    bool done() const;

  private:
    TimePs next_hook_time() const;
    void fire_hooks(TimePs now);

    RunControl& run_;
    Engine engine_;
    Clocked* leader_ = nullptr;
    std::vector<Clocked*> followers_;
    std::vector<TimeHook*> hooks_;
    TimePs run_ahead_ps_ = 0;
    TimePs stop_time_ = 0;
    bool preempted_ = false;
    bool breakpoint_ = false;
    std::atomic<bool> pause_requested_{false};
    std::atomic<bool> interrupt_requested_{false};
    static_assert(std::atomic<bool>::is_always_lock_free, "request_interrupt() must be async-signal-safe");
};

} // namespace gap8
