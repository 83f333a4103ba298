#pragma once
// The event engine: global time in picoseconds and one queue of events. Events
// at the same time run in the order they were scheduled, so every run is
// deterministic. Components that have nothing to do schedule nothing.
#include <cstdint>
#include <queue>
#include <vector>

#include "sim/engine/clock_domain.h"
#include "sim/engine/event.h"
#include "sim/engine/time.h"

namespace gap8 {

class Engine {
  public:
    TimePs now() const { return now_; }

    /// Schedules (or reschedules) `event` at absolute time `time` (>= now).
    void schedule_at(Event& event, TimePs time);
    /// Schedules `event` at the start of cycle `cycle` of `domain`.
    void schedule_at_cycle(Event& event, const ClockDomain& domain, uint64_t cycle) {
        schedule_at(event, domain.time_of_cycle(cycle));
    }
    void cancel(Event& event);

    /// Time of the earliest pending event, or kTimeNever.
    TimePs next_event_time();
    /// How many times schedule_at() was called so far. While it stays the same and no event runs,
    /// next_event_time() can only move later (cancel() takes events away), never earlier.
    uint64_t schedules() const { return next_seq_; }

    /// Runs events until none is left, `stop()` is called or the next event is after `until`.
    void run(TimePs until = kTimeNever);
    /// Makes run() return after the current event.
    void stop() { stop_requested_ = true; }
    bool idle() { return next_event_time() == kTimeNever; }

  private:
    struct Entry {
        TimePs time;
        uint64_t seq;
        uint64_t generation;
        Event* event;
        bool operator>(const Entry& o) const { return time != o.time ? time > o.time : seq > o.seq; }
    };
    void drop_stale();

    TimePs now_ = 0;
    uint64_t next_seq_ = 0;
    bool stop_requested_ = false;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue_;
};

} // namespace gap8
