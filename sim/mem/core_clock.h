#pragma once
// The part of a core's clock that the memory system may act on: how far the core's run loop
// may go, and why a device stopped it early. Owned by the core (in its Hart); the core's bus
// holds a pointer to it.
#include <atomic>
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
    /// The run loop returns once the core's cycles reach it. Atomic (relaxed: a plain load and store on
    /// the host) so that a signal handler may cut a run short through interrupt().
    std::atomic<uint64_t> limit{0};
    uint8_t stop = kNone;

    /// The limit the run loop compares the core's cycles with.
    uint64_t cycle_limit() const { return limit.load(std::memory_order_relaxed); }
    /// Starts a run that may go up to `cycle_limit`.
    void arm(uint64_t cycle_limit) {
        limit.store(cycle_limit, std::memory_order_relaxed);
        stop = kNone;
    }
    /// Ends the run loop after the current instruction, for `why`.
    void request_stop(uint8_t why) {
        limit.store(0, std::memory_order_relaxed);
        stop |= why;
    }
    /// Ends the run loop after the current instruction, as if its limit were reached (SIGINT: the
    /// scheduler then sees its interrupt request). Async-signal-safe.
    void interrupt() noexcept { limit.store(0, std::memory_order_relaxed); }
    static_assert(std::atomic<uint64_t>::is_always_lock_free, "interrupt() must be async-signal-safe");
};

} // namespace gap8
