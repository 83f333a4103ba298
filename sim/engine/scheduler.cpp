#include "sim/engine/scheduler.h"

#include <algorithm>
#include <stdexcept>

namespace gap8 {

bool Scheduler::done() const {
    if (run_.halted || (leader_ && leader_->faulted())) return true;
    for (const Clocked* f : followers_)
        if (f->faulted()) return true;
    return false;
}

bool Scheduler::followers_busy() {
    for (const Clocked* f : followers_)
        if (f->running()) return true;
    return engine_.next_event_time() != kTimeNever;
}

TimePs Scheduler::followers_time() const {
    TimePs t = kTimeNever;
    for (const Clocked* f : followers_)
        if (f->running()) t = std::min(t, f->time());
    return t;
}

TimePs Scheduler::next_hook_time() const {
    TimePs t = kTimeNever;
    for (const TimeHook* h : hooks_)
        t = std::min(t, h->next_time());
    return t;
}

void Scheduler::fire_hooks(TimePs now) {
    for (TimeHook* h : hooks_)
        if (h->next_time() != kTimeNever && now >= h->next_time()) h->fire(now);
}

void Scheduler::catch_up(TimePs until) {
    preempted_ = false;
    while (!preempted_ && !done() && !interrupted()) {
        // Where the followers stop, asked again each time: a follower's stop points can move while it
        // runs (the cluster's epochs restart when a core wakes up alone), and a stop that is no longer
        // one would cut the cluster inside an epoch, changing the order of its cores' accesses.
        TimePs stop = until;
        for (const Clocked* f : followers_)
            stop = std::max(stop, f->stop_point(until));
        const TimePs te = engine_.next_event_time();
        Clocked* next = nullptr;
        TimePs tc = kTimeNever;
        for (Clocked* f : followers_) {
            if (!f->running()) continue;
            const TimePs t = f->time();
            if (t < tc) tc = t, next = f;
        }
        const TimePs first = std::min(te, tc);
        if (first >= stop || first == kTimeNever) return;
        if (te <= tc) {
            engine_.run(te); // every follower has reached the event's time
            continue;
        }
        next->run_to(std::min(te, stop));
    }
}

StopReason Scheduler::run(TimePs limit_ps) {
    if (!leader_) throw std::logic_error("Scheduler::run: no leader");
    Clocked& lead = *leader_;
    pause_requested_.store(false, std::memory_order_relaxed);
    breakpoint_ = false;
    StopReason reason = StopReason::Limit;
    for (;;) {
        if (done()) break;
        if (interrupted()) {
            reason = StopReason::Interrupted;
            break;
        }
        if (pause_requested_.exchange(false, std::memory_order_relaxed)) {
            reason = StopReason::Paused;
            break;
        }
        if (breakpoint_) {
            reason = StopReason::Breakpoint;
            break;
        }
        const bool busy = followers_busy();
        if (!lead.running() && !busy) {
            reason = StopReason::Deadlock;
            break;
        }
        const TimePs hook_ps = next_hook_time();
        TimePs until = 0;
        if (lead.running()) {
            if (lead.time() >= limit_ps) {
                reason = StopReason::Limit;
                break;
            }
            // Alone, the leader runs to the next hook; with followers at work, one window ahead of them.
            TimePs stop_ps = std::min(hook_ps, limit_ps);
            if (busy) stop_ps = std::min(stop_ps, lead.time() + run_ahead_ps_);
            lead.run_to(stop_ps);
            if (done()) break;
            until = lead.running() ? lead.time() : std::min(hook_ps, limit_ps);
        } else {
            until = std::min(hook_ps, limit_ps);
        }
        // The followers catch up with the leader (or, while it sleeps, run until one wakes it).
        catch_up(until);
        const TimePs now = lead.running() ? lead.time() : std::max(until, lead.time());
        fire_hooks(now);
        if (!lead.running() && followers_busy() && now >= limit_ps && followers_time() >= limit_ps) {
            reason = StopReason::Limit;
            break;
        }
    }
    if (run_.halted)
        reason = StopReason::Exited;
    else if (done())
        reason = StopReason::Fault;

    stop_time_ = lead.time();
    if (!lead.running())
        stop_time_ = std::max(stop_time_, followers_time() == kTimeNever ? 0 : followers_time());
    lead.settle(stop_time_);
    for (Clocked* f : followers_)
        f->settle(stop_time_);
    return reason;
}

} // namespace gap8
