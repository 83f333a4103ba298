// The event unit's SW event, barrier, dispatch and mutex registers: decoding, and the waits
// and wake-ups they cause (the resources' state machines are in eu_sync_units.cpp).
#include <bit>

#include "sim/periph/eu_v3_regs.h"
#include "sim/periph/event_unit.h"

namespace gap8 {

using namespace eu_v3;

bool EventUnit::sw_events(uint32_t offset, MemRequest& r, uint64_t cycle, int requester) {
    const uint32_t group = offset & ~0x3Fu; // trigger, trigger-and-wait, trigger-and-wait-clear
    const uint32_t event = (offset & 0x3F) / 4;
    if (event >= kSwEvents) return false;
    if (group == kTriggerSwEvent) {
        if (!r.is_write) return false;
        deliver(sw_event_targets(r.data & all_cores_), 1u << (kEventSw0 + event), cycle);
        return true;
    }
    if (group != kTriggerSwEventWait && group != kTriggerSwEventWaitClear) return false;
    if (r.is_write || requester < 0) return false;
    const uint32_t core = static_cast<uint32_t>(requester);
    deliver(sw_event_targets(cores_[core].sw_events_mask), 1u << (kEventSw0 + event), cycle);
    wait_event(core, r, cycle, group == kTriggerSwEventWaitClear);
    return true;
}

void EventUnit::barrier_done(const EuBarrier& b) {
    stats_.barrier_completions++;
    if (barrier_observer_) barrier_observer_(uint32_t(&b - barriers_.data()), b.fire_cycle());
    deliver(b.target_mask(), 1u << kEventBarrier, b.fire_cycle());
}

bool EventUnit::barrier(uint32_t offset, MemRequest& r, uint64_t cycle, int requester) {
    const uint32_t index = offset / kBarrierBytes;
    if (index >= barriers_.size()) return false;
    EuBarrier& b = barriers_[index];
    const bool w = r.is_write;
    const uint32_t mask = r.data & all_cores_;
    bool done = false;
    switch (offset % kBarrierBytes) {
    case kBarTriggerMask:
        if (!w)
            r.data = b.trigger_mask();
        else
            done = b.write_trigger_mask(mask, cycle);
        break;
    case kBarStatus:
        if (!w)
            r.data = b.status();
        else
            done = b.write_status(mask, cycle);
        break;
    case kBarStatusSummary: {
        if (w) return false;
        uint32_t summary = 0;
        for (const EuBarrier& other : barriers_)
            summary |= other.status();
        r.data = summary;
        break;
    }
    case kBarTargetMask:
        if (!w)
            r.data = b.target_mask();
        else
            done = b.write_target_mask(mask, cycle);
        break;
    case kBarTrigger:
        if (!w) return false;
        done = b.arrive(mask, cycle);
        break;
    case kBarTriggerSelf: // read or write, as in GVSoC; only the demux knows who asks
        if (requester < 0) return false;
        if (!w) r.data = 0;
        done = b.arrive(1u << requester, cycle);
        break;
    case kBarTriggerWait:
    case kBarTriggerWaitClear: {
        if (w || requester < 0) return false;
        const uint32_t core = static_cast<uint32_t>(requester);
        if (b.arrive(1u << core, cycle)) barrier_done(b);
        wait_event(core, r, cycle, offset % kBarrierBytes == kBarTriggerWaitClear);
        return true;
    }
    default: return false;
    }
    if (done) barrier_done(b);
    return true;
}

bool EventUnit::dispatch(uint32_t offset, MemRequest& r, uint64_t cycle, uint32_t core) {
    if (offset == kDispatchTeamConfig) {
        if (r.is_write)
            dispatch_.set_team(r.data);
        else
            r.data = dispatch_.team();
        return true;
    }
    if (offset != kDispatchFifoAccess) return false;
    if (r.is_write) {
        uint32_t waiting = 0;
        for (uint32_t i = 0; i < nb_cores(); ++i)
            if (cores_[i].wait == WaitKind::Dispatch) waiting |= 1u << i;
        EuDispatchFifo::PushResult pushed = dispatch_.push(r.data, cycle, waiting);
        stats_.dispatch_pushes++;
        if (pushed.overflow) stats_.dispatch_overflows++;
        for (uint32_t m = pushed.delivered; m != 0; m &= m - 1) {
            stats_.dispatch_pops++;
            wake(static_cast<uint32_t>(std::countr_zero(m)), cycle, r.data);
        }
        return true;
    }
    cores_[core].stats.wait_requests++;
    if (auto value = dispatch_.pop(core)) {
        stats_.dispatch_pops++;
        serve_now(core, r, cycle, value->push_cycle, value->value);
    } else {
        sleep(core, r, cycle, WaitKind::Dispatch, false);
    }
    return true;
}

bool EventUnit::mutex(uint32_t offset, MemRequest& r, uint64_t cycle, uint32_t core) {
    const uint32_t index = offset / 4;
    if (index >= mutexes_.size()) return false;
    EuMutex& m = mutexes_[index];
    if (r.is_write) {
        if (auto next = m.unlock(r.data, cycle)) {
            stats_.mutex_locks++;
            wake(*next, cycle, r.data);
        }
        return true;
    }
    cores_[core].stats.wait_requests++;
    if (m.lock(core)) {
        stats_.mutex_locks++;
        serve_now(core, r, cycle, m.free_since_cycle(), m.message());
    } else {
        stats_.mutex_contentions++;
        sleep(core, r, cycle, WaitKind::Mutex, false);
    }
    return true;
}

} // namespace gap8
