#pragma once
// The part of a core's clock that the memory system may act on: how far the core's run loop
// may go, and why a device stopped it early. Owned by the core (in its Hart); the core's bus
// holds a pointer to it.
#include <cstdint>

namespace gap8 {

struct CoreClock {
    /// Why a device (or the bus) ended the core's run loop after the current instruction.
    enum Stop : uint8_t {
        kNone = 0,
        kWait = 1,  ///< a load asked to sleep on a device (MemRequest::wait): the core sleeps
        kYield = 2, ///< the access must be seen by the scheduler before the core goes on
        kHalt = 4,  ///< the run is over (end of computation, tohost)
    };
    uint64_t limit = 0; ///< the run loop returns once the core's cycles reach it
    uint8_t stop = kNone;

    /// Starts a run that may go up to `cycle_limit`.
    void arm(uint64_t cycle_limit) {
        limit = cycle_limit;
        stop = kNone;
    }
    /// Ends the run loop after the current instruction, for `why`.
    void request_stop(uint8_t why) {
        limit = 0;
        stop |= why;
    }
};

} // namespace gap8
