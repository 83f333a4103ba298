#include "sim/engine/engine.h"

#include <stdexcept>

namespace gap8 {

void Engine::schedule_at(Event& event, TimePs time) {
    if (time < now_) throw std::logic_error("event scheduled in the past");
    event.time_ = time;
    event.scheduled_ = true;
    ++event.generation_;
    queue_.push(Entry{time, next_seq_++, event.generation_, &event});
}

void Engine::cancel(Event& event) {
    if (!event.scheduled_) return;
    event.scheduled_ = false;
    ++event.generation_;
}

void Engine::drop_stale() {
    while (!queue_.empty()) {
        const Entry& top = queue_.top();
        if (top.event->scheduled_ && top.event->generation_ == top.generation) return;
        queue_.pop();
    }
}

TimePs Engine::next_event_time() {
    drop_stale();
    return queue_.empty() ? kTimeNever : queue_.top().time;
}

void Engine::run(TimePs until) {
    stop_requested_ = false;
    while (!stop_requested_) {
        drop_stale();
        if (queue_.empty() || queue_.top().time > until) break;
        Entry entry = queue_.top();
        queue_.pop();
        now_ = entry.time;
        entry.event->scheduled_ = false;
        entry.event->thunk_(entry.event->owner_);
    }
}

} // namespace gap8
