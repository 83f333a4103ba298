#pragma once
// An event is a member of the component that schedules it (no allocation per
// event); it calls one member function of its owner, bound at compile time.
#include <cstdint>

#include "sim/engine/time.h"

namespace gap8 {

class Engine;

class Event {
  public:
    /// An event that calls `(owner->*Method)()`.
    template <class Owner, void (Owner::*Method)()>
    static Event bind(Owner* owner) {
        return Event(owner, [](void* o) { (static_cast<Owner*>(o)->*Method)(); });
    }

    bool scheduled() const { return scheduled_; }
    TimePs time() const { return time_; }

  private:
    friend class Engine;
    using Thunk = void (*)(void*);
    Event(void* owner, Thunk thunk) : owner_(owner), thunk_(thunk) {}

    void* owner_;
    Thunk thunk_;
    TimePs time_ = 0;
    uint64_t generation_ = 0; ///< bumped on (re)schedule and cancel; stale queue entries are skipped
    bool scheduled_ = false;
};

} // namespace gap8
