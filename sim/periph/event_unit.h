#pragma once
// The event unit v3 (eu_v3) as a memory-mapped device: per-core event buffers and masks,
// the clock-gating waits (p.elw), SW events, hardware barriers, the dispatch FIFO and the
// hardware mutex (gap8.md A4, A7, A11). One class for the cluster's unit (8 cores) and the
// FC's (1 core, cluster id 32). Register map: eu_v3_regs.h; resources: eu_sync_units.h.
//
// Timing rule (cycles of this unit's clock domain; L = wait_request_latency_cycles 6,
// W = wakeup_latency_cycles 2):
//   * Every request has a request cycle r = domain.cycle_at(request.time_ps).
//   * A wait request (EVENT_WAIT, EVENT_WAIT_CLEAR, SW trigger-and-wait, barrier
//     TRIGGER_WAIT/_CLEAR, dispatch pop, mutex lock) completes at
//         resume = max(r + L, E) + W
//     where E is the cycle its condition becomes true: the arrival of the (first) masked
//     event bit, the push of the popped value, the unlock that frees or hands over the
//     mutex. If the unit already knows E when the request reaches it (the event is
//     pending, the value or the mutex is there), the request is served at once with
//     latency_cycles += resume - r (L + W = 8 when E <= r + L). Otherwise it sets
//     request.wait and, once E is known, calls CoreWaker::wake(core, resume, value).
//     GVSoC always puts the core to sleep and answers W cycles after the event, having
//     charged L to the request: the same resume cycle.
//     CoreWaker::wake is called from inside access() or trigger(): it must schedule the
//     resume, not run the core (which would re-enter the unit).
//   * Every other access adds no latency (the bus charges the window's latency). A SW
//     event, a barrier completion or a push takes effect at the r of the access causing it.
//     An access that wakes another core sets request.yield.
//   * An event bit remembers the cycle it arrived, so events dated ahead (trigger() from a
//     component that knows its completion cycle) and requests processed out of time order
//     still wake cores at the right cycle; registers read at r show the bits arrived by r.
//
// Values returned by waits: EVENT_WAIT* and the trigger-and-waits return buffer & mask at
// the resume cycle (the bits that woke the core; *_CLEAR clears exactly those bits); a
// dispatch pop returns the value; a mutex lock returns the message written by the last
// unlock (0 after reset), as in the RTL.
//
// Semantics checked against the eu_v3 RTL (pulp-platform event_unit_flex) and GVSoC's
// eu_v3_impl.cpp:
//   * MASK_AND / MASK_IRQ_AND / SW_EVENTS_MASK_AND clear the written bits, *_OR set them.
//   * A SW event trigger (write) with core mask 0 triggers every core. The trigger-and-wait
//     reads (+0x40, +0x80) trigger for the requester's SW_EVENTS_MASK (0: every core).
//   * A barrier completes when TRIGGER_MASK != 0 and STATUS == TRIGGER_MASK (RTL); STATUS
//     resets and event bit 16 goes to TARGET_MASK's cores (0: none).
//   * Dispatch and mutex waits end when the value / the mutex is theirs, whatever MASK says
//     (silicon and GVSoC wake them through MASK bits 18 / 17, which the runtime enables;
//     a core without them would hang there). They leave no event bit in the buffer.
//   * STATUS reads 1 while the core runs, 0 while it waits (RTL: core_clock_en).
// Not modelled (access -> false): interrupts (MASK_IRQ is only stored), the loop area, the
// SoC event FIFO, the external events, the secure area; waits through the global window
// (the RTL serves them only through the demux). An access other than 32 bits, an unknown
// offset, a read of a write-only register or a write of a read-only one returns false.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/engine/clock_domain.h"
#include "sim/mem/core_waker.h"
#include "sim/mem/device.h"
#include "sim/periph/eu_sync_units.h"
#include "sim/periph/event_unit_params.h"

namespace gap8 {

class EventUnit {
  public:
    struct CoreStats {
        uint64_t wait_requests = 0;   ///< waits that reached the unit (every kind)
        uint64_t immediate_waits = 0; ///< completed ones whose condition held by r + L (8 cycles)
        uint64_t wakeups = 0;         ///< completed ones that slept (the condition came later)
        uint64_t sleep_cycles = 0;    ///< sum of resume - r over the completed waits
    };
    struct Stats {
        uint64_t barrier_completions = 0;
        uint64_t dispatch_pushes = 0;
        uint64_t dispatch_pops = 0;      ///< values taken by cores
        uint64_t dispatch_overflows = 0; ///< pushes that overwrote an entry not read by all
        uint64_t mutex_locks = 0;        ///< times a mutex was taken (at once or handed over)
        uint64_t mutex_contentions = 0;  ///< lock requests that had to wait for the holder
    };

    EventUnit(std::string name, const ClockDomain& domain, const EventUnitParams& params, uint32_t cluster_id,
              uint32_t nb_cores, CoreWaker& waker);
    EventUnit(const EventUnit&) = delete;
    EventUnit& operator=(const EventUnit&) = delete;

    /// The global window (cluster: 0x10200800, 0x800 bytes): every core's registers, the
    /// barriers and the SW event triggers, for any initiator.
    Device& global() { return global_; }
    /// The per-core (demux) window (0x00204000 / 0x10204000, 0x400 bytes): the requesting
    /// core's own registers, waits, dispatch, mutex, SW events and barriers. Refuses
    /// initiators of another cluster.
    Device& demux() { return demux_; }

    /// Events from other components (DMA, timers, the cluster controller, another clock
    /// domain): sets `event_bits` in the buffers of the cores of `core_mask` at `cycle` of
    /// this unit's domain (it may be ahead of the requests seen so far).
    void trigger(uint32_t core_mask, uint32_t event_bits, uint64_t cycle);

    uint32_t nb_cores() const { return static_cast<uint32_t>(cores_.size()); }
    uint32_t cluster_id() const { return cluster_id_; }
    /// True while `core` waits for a condition the unit does not know yet.
    bool waiting(uint32_t core) const { return cores_[core].wait != WaitKind::None; }
    const CoreStats& core_stats(uint32_t core) const { return cores_[core].stats; }
    const Stats& stats() const { return stats_; }
    /// A hardware barrier completed at `cycle` (the cluster cycle its waiters are released at; the
    /// timeline). Once per barrier, off the hot path.
    using BarrierObserver = std::function<void(uint32_t barrier, uint64_t cycle)>;
    void set_barrier_observer(BarrierObserver observer) { barrier_observer_ = std::move(observer); }

  private:
    BarrierObserver barrier_observer_;
    class Window : public Device {
      public:
        Window(EventUnit& unit, std::string name, bool demux)
            : unit_(unit), name_(std::move(name)), demux_(demux) {}
        std::string_view name() const override { return name_; }
        bool access(MemRequest& request) override;

      private:
        EventUnit& unit_;
        std::string name_;
        bool demux_;
    };

    enum class WaitKind : uint8_t { None, Event, Dispatch, Mutex };

    struct Core {
        uint32_t mask = 0;
        uint32_t irq_mask = 0;
        uint32_t sw_events_mask = 0;
        uint32_t buffer = 0;
        std::array<uint64_t, 32> arrival_cycle{}; ///< of each pending buffer bit
        WaitKind wait = WaitKind::None;
        bool clear_on_wake = false;
        uint64_t wait_request_cycle = 0;
        uint64_t resume_cycle = 0; ///< of the latest completed wait
        CoreStats stats;
    };

    bool access(MemRequest& r, bool demux);
    bool access_global(MemRequest& r, uint64_t cycle);
    bool access_demux(MemRequest& r, uint64_t cycle);
    bool core_register(uint32_t core, uint32_t offset, MemRequest& r, uint64_t cycle, bool own);
    bool sw_events(uint32_t offset, MemRequest& r, uint64_t cycle, int requester);
    bool barrier(uint32_t offset, MemRequest& r, uint64_t cycle, int requester);
    bool dispatch(uint32_t offset, MemRequest& r, uint64_t cycle, uint32_t core);
    bool mutex(uint32_t offset, MemRequest& r, uint64_t cycle, uint32_t core);

    /// Sets `bits` for the cores of `core_mask` at `cycle` and wakes the event waits they satisfy.
    void deliver(uint32_t core_mask, uint32_t bits, uint64_t cycle);
    void barrier_done(const EuBarrier& barrier);
    uint32_t arrived_bits(const Core& c, uint64_t cycle) const;
    uint32_t sw_event_targets(uint32_t mask) const { return mask == 0 ? all_cores_ : mask; }

    uint64_t resume_cycle(uint64_t request_cycle, uint64_t ready_cycle) const;
    /// The requesting core's event wait: served at once or put to sleep.
    void wait_event(uint32_t core, MemRequest& r, uint64_t cycle, bool clear);
    /// Wakes `core` if it sleeps in an event wait that its buffer now satisfies (from `cycle` on).
    void check_event_wait(uint32_t core, uint64_t cycle);
    /// Takes the bits of `masked` arrived by `resume` as the wait's value (clearing them if asked).
    uint32_t take_event_bits(Core& c, uint32_t masked, uint64_t resume, bool clear);
    void serve_now(uint32_t core, MemRequest& r, uint64_t cycle, uint64_t ready_cycle, uint32_t value);
    void sleep(uint32_t core, MemRequest& r, uint64_t cycle, WaitKind kind, bool clear);
    void wake(uint32_t core, uint64_t ready_cycle, uint32_t value);
    void count_wait(Core& c, uint64_t request_cycle, uint64_t ready_cycle, uint64_t resume);

    std::string name_;
    const ClockDomain& domain_;
    EventUnitParams params_;
    uint32_t cluster_id_;
    uint32_t all_cores_;
    CoreWaker& waker_;
    std::vector<Core> cores_;
    std::vector<EuBarrier> barriers_;
    EuDispatchFifo dispatch_;
    std::vector<EuMutex> mutexes_;
    Stats stats_;
    bool woke_ = false; ///< the access being served woke a core (it then yields)
    Window global_;
    Window demux_;
};

} // namespace gap8
