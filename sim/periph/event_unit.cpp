// The event unit's windows, per-core registers, event delivery and waits (timing rule in
// event_unit.h). The SW event, barrier, dispatch and mutex registers: event_unit_sync.cpp.
#include "sim/periph/event_unit.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "sim/periph/eu_v3_regs.h"

namespace gap8 {

using namespace eu_v3;

EventUnit::EventUnit(std::string name, const ClockDomain& domain, const EventUnitParams& params,
                     uint32_t cluster_id, uint32_t nb_cores, CoreWaker& waker)
    : name_(std::move(name)), domain_(domain), params_(params), cluster_id_(cluster_id),
      all_cores_(nb_cores >= 32 ? ~0u : (1u << nb_cores) - 1), waker_(waker), cores_(nb_cores),
      barriers_(params.barriers), dispatch_(params.dispatch_fifo_depth, nb_cores), mutexes_(params.mutexes),
      global_(*this, name_, false), demux_(*this, name_ + ".demux", true) {
    if (nb_cores == 0 || nb_cores > kCoreSlots)
        throw std::invalid_argument(name_ + ": nb_cores must be 1.." + std::to_string(kCoreSlots));
    if (params.barriers > kBarrierAreaBytes / kBarrierBytes)
        throw std::invalid_argument(name_ + ": at most 16 barriers");
    if (params.mutexes > (kDemuxSwEventsOffset - kDemuxMutexOffset) / 4)
        throw std::invalid_argument(name_ + ": at most 16 mutexes");
}

bool EventUnit::Window::access(MemRequest& request) { return unit_.access(request, demux_); }

bool EventUnit::access(MemRequest& r, bool demux) {
    if (r.size != 4 || (r.offset & 3) != 0) return false;
    const uint64_t cycle = domain_.cycle_at(r.time_ps);
    woke_ = false;
    bool ok = demux ? access_demux(r, cycle) : access_global(r, cycle);
    if (woke_) r.yield = true; // other cores run again: let the scheduler see it
    return ok;
}

bool EventUnit::access_global(MemRequest& r, uint64_t cycle) {
    const uint32_t off = r.offset;
    if (off < kBarrierAreaOffset) {
        uint32_t core = off / kCoreAreaBytes;
        if (core >= nb_cores()) return false;
        return core_register(core, off % kCoreAreaBytes, r, cycle, false);
    }
    if (off < kSwEventsAreaOffset) return barrier(off - kBarrierAreaOffset, r, cycle, -1);
    if (off < kSocEventsAreaOffset) return sw_events(off - kSwEventsAreaOffset, r, cycle, -1);
    return false; // SoC event FIFO, external events: not modelled
}

bool EventUnit::access_demux(MemRequest& r, uint64_t cycle) {
    if ((r.initiator >> 5) != cluster_id_) return false;
    const uint32_t core = r.initiator & 0x1f;
    if (core >= nb_cores()) return false;
    const uint32_t off = r.offset;
    if (off < kDemuxCoreOffset + kCoreAreaBytes) return core_register(core, off, r, cycle, true);
    if (off < kDemuxDispatchOffset) return false; // secure area, loop: not modelled
    if (off < kDemuxMutexOffset) return dispatch(off - kDemuxDispatchOffset, r, cycle, core);
    if (off < kDemuxSwEventsOffset) return mutex(off - kDemuxMutexOffset, r, cycle, core);
    if (off < kDemuxBarrierOffset) return sw_events(off - kDemuxSwEventsOffset, r, cycle, int(core));
    if (off < kDemuxWindowBytes) return barrier(off - kDemuxBarrierOffset, r, cycle, int(core));
    return false;
}

bool EventUnit::core_register(uint32_t core, uint32_t offset, MemRequest& r, uint64_t cycle, bool own) {
    Core& c = cores_[core];
    const bool w = r.is_write;
    switch (offset) {
    case kMask:
        if (!w) {
            r.data = c.mask;
            return true;
        }
        c.mask = r.data;
        check_event_wait(core, cycle); // another core may unmask a sleeping core's events
        return true;
    case kMaskAnd:
        if (!w) return false;
        c.mask &= ~r.data;
        return true;
    case kMaskOr:
        if (!w) return false;
        c.mask |= r.data;
        check_event_wait(core, cycle);
        return true;
    case kMaskIrq:
        if (w)
            c.irq_mask = r.data;
        else
            r.data = c.irq_mask;
        return true;
    case kMaskIrqAnd:
        if (!w) return false;
        c.irq_mask &= ~r.data;
        return true;
    case kMaskIrqOr:
        if (!w) return false;
        c.irq_mask |= r.data;
        return true;
    case kStatus:
        if (w) return false;
        r.data = (c.wait == WaitKind::None && cycle >= c.resume_cycle) ? 1 : 0;
        return true;
    case kBuffer:
    case kBufferMasked:
    case kBufferIrqMasked: {
        if (w) return false;
        uint32_t bits = arrived_bits(c, cycle);
        r.data = offset == kBuffer ? bits : bits & (offset == kBufferMasked ? c.mask : c.irq_mask);
        return true;
    }
    case kBufferClear:
        if (!w) return false;
        c.buffer &= ~(r.data & arrived_bits(c, cycle)); // events dated after r stay
        return true;
    case kSwEventsMask:
        if (w)
            c.sw_events_mask = r.data & all_cores_;
        else
            r.data = c.sw_events_mask;
        return true;
    case kSwEventsMaskAnd:
        if (!w) return false;
        c.sw_events_mask &= ~r.data;
        return true;
    case kSwEventsMaskOr:
        if (!w) return false;
        c.sw_events_mask |= r.data & all_cores_;
        return true;
    case kEventWait:
    case kEventWaitClear:
        if (w || !own) return false;
        wait_event(core, r, cycle, offset == kEventWaitClear);
        return true;
    default: return false;
    }
}

void EventUnit::trigger(uint32_t core_mask, uint32_t event_bits, uint64_t cycle) {
    deliver(core_mask & all_cores_, event_bits, cycle);
}

void EventUnit::deliver(uint32_t core_mask, uint32_t bits, uint64_t cycle) {
    for (uint32_t m = core_mask; m != 0; m &= m - 1) {
        uint32_t core = static_cast<uint32_t>(std::countr_zero(m));
        Core& c = cores_[core];
        for (uint32_t b = bits; b != 0; b &= b - 1) {
            int bit = std::countr_zero(b);
            // A pending bit keeps its earliest arrival (the buffer holds bits, not counts).
            if (c.buffer & (1u << bit))
                c.arrival_cycle[bit] = std::min(c.arrival_cycle[bit], cycle);
            else
                c.arrival_cycle[bit] = cycle;
        }
        c.buffer |= bits;
        check_event_wait(core, cycle);
    }
}

uint32_t EventUnit::arrived_bits(const Core& c, uint64_t cycle) const {
    uint32_t bits = 0;
    for (uint32_t b = c.buffer; b != 0; b &= b - 1) {
        int bit = std::countr_zero(b);
        if (c.arrival_cycle[bit] <= cycle) bits |= 1u << bit;
    }
    return bits;
}

uint64_t EventUnit::resume_cycle(uint64_t request_cycle, uint64_t ready_cycle) const {
    return std::max(request_cycle + params_.wait_request_latency_cycles, ready_cycle) +
           params_.wakeup_latency_cycles;
}

uint32_t EventUnit::take_event_bits(Core& c, uint32_t masked, uint64_t resume, bool clear) {
    uint32_t value = arrived_bits(c, resume) & masked;
    if (clear) c.buffer &= ~value;
    return value;
}

static uint64_t earliest_arrival(const std::array<uint64_t, 32>& arrival, uint32_t bits) {
    uint64_t earliest = UINT64_MAX;
    for (uint32_t b = bits; b != 0; b &= b - 1)
        earliest = std::min(earliest, arrival[std::countr_zero(b)]);
    return earliest;
}

void EventUnit::wait_event(uint32_t core, MemRequest& r, uint64_t cycle, bool clear) {
    Core& c = cores_[core];
    c.stats.wait_requests++;
    uint32_t masked = c.buffer & c.mask;
    if (masked == 0) return sleep(core, r, cycle, WaitKind::Event, clear);
    uint64_t ready = earliest_arrival(c.arrival_cycle, masked);
    uint32_t value = take_event_bits(c, masked, resume_cycle(cycle, ready), clear);
    serve_now(core, r, cycle, ready, value);
}

void EventUnit::check_event_wait(uint32_t core, uint64_t cycle) {
    Core& c = cores_[core];
    if (c.wait != WaitKind::Event) return;
    uint32_t masked = c.buffer & c.mask;
    if (masked == 0) return;
    uint64_t ready = std::max(cycle, earliest_arrival(c.arrival_cycle, masked));
    uint32_t value = take_event_bits(c, masked, resume_cycle(c.wait_request_cycle, ready), c.clear_on_wake);
    wake(core, ready, value);
}

void EventUnit::serve_now(uint32_t core, MemRequest& r, uint64_t cycle, uint64_t ready_cycle,
                          uint32_t value) {
    uint64_t resume = resume_cycle(cycle, ready_cycle);
    r.latency_cycles += static_cast<uint32_t>(resume - cycle);
    r.data = value;
    count_wait(cores_[core], cycle, ready_cycle, resume);
}

void EventUnit::sleep(uint32_t core, MemRequest& r, uint64_t cycle, WaitKind kind, bool clear) {
    Core& c = cores_[core];
    c.wait = kind;
    c.clear_on_wake = clear;
    c.wait_request_cycle = cycle;
    r.wait = true;
}

void EventUnit::wake(uint32_t core, uint64_t ready_cycle, uint32_t value) {
    Core& c = cores_[core];
    uint64_t resume = resume_cycle(c.wait_request_cycle, ready_cycle);
    c.wait = WaitKind::None;
    count_wait(c, c.wait_request_cycle, ready_cycle, resume);
    woke_ = true;
    waker_.wake(core, resume, value);
}

void EventUnit::count_wait(Core& c, uint64_t request_cycle, uint64_t ready_cycle, uint64_t resume) {
    if (ready_cycle <= request_cycle + params_.wait_request_latency_cycles)
        c.stats.immediate_waits++;
    else
        c.stats.wakeups++;
    c.stats.sleep_cycles += resume - request_cycle;
    c.resume_cycle = resume;
}

} // namespace gap8
