// The barrier, dispatch FIFO and mutex state machines of the event unit (eu_sync_units.h).
#include "sim/periph/eu_sync_units.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace gap8 {

bool EuBarrier::changed(uint64_t cycle) {
    round_cycle_ = std::max(round_cycle_, cycle);
    if (trigger_mask_ == 0 || status_ != trigger_mask_) return false;
    status_ = 0;
    fire_cycle_ = round_cycle_;
    round_cycle_ = 0;
    return true;
}

bool EuBarrier::arrive(uint32_t cores, uint64_t cycle) {
    status_ |= cores;
    return changed(cycle);
}

bool EuBarrier::write_trigger_mask(uint32_t mask, uint64_t cycle) {
    trigger_mask_ = mask;
    return changed(cycle);
}

bool EuBarrier::write_status(uint32_t status, uint64_t cycle) {
    status_ = status;
    return changed(cycle);
}

bool EuBarrier::write_target_mask(uint32_t mask, uint64_t cycle) {
    target_mask_ = mask;
    return changed(cycle);
}

EuDispatchFifo::EuDispatchFifo(uint32_t depth, uint32_t nb_cores)
    : entries_(depth), read_index_(nb_cores, 0), all_cores_(nb_cores >= 32 ? ~0u : (1u << nb_cores) - 1) {
    if (depth == 0) throw std::invalid_argument("event unit: dispatch_fifo_depth must be > 0");
}

std::optional<EuDispatchFifo::Value> EuDispatchFifo::pop(uint32_t core) {
    const uint32_t bit = 1u << core;
    uint32_t& index = read_index_[core];
    // As the RTL: step over entries that are not for this core, up to the write pointer.
    while (!(entries_[index].unread & bit) && index != write_index_)
        index = next(index);
    Entry& e = entries_[index];
    if (!(e.unread & bit)) return std::nullopt;
    e.unread &= ~bit;
    index = next(index);
    return Value{e.value, e.push_cycle};
}

EuDispatchFifo::PushResult EuDispatchFifo::push(uint32_t value, uint64_t cycle, uint32_t waiting) {
    PushResult result;
    Entry& e = entries_[write_index_];
    result.overflow = e.unread != 0;
    e = Entry{value, team_, cycle};
    write_index_ = next(write_index_);
    // A waiting core's read pointer is at the entry just written (it stepped up to the write
    // pointer before it slept): it takes the value or steps over it.
    for (uint32_t m = waiting; m != 0; m &= m - 1) {
        uint32_t core = static_cast<uint32_t>(std::countr_zero(m));
        uint32_t bit = 1u << core;
        if (e.unread & bit) {
            e.unread &= ~bit;
            result.delivered |= bit;
        }
        read_index_[core] = write_index_;
    }
    return result;
}

bool EuMutex::lock(uint32_t core) {
    if (!locked_) {
        locked_ = true;
        return true;
    }
    waiting_ |= 1u << core;
    return false;
}

std::optional<uint32_t> EuMutex::unlock(uint32_t message, uint64_t cycle) {
    message_ = message;
    if (waiting_ == 0) {
        if (locked_) free_since_cycle_ = cycle;
        locked_ = false;
        return std::nullopt;
    }
    uint32_t core = static_cast<uint32_t>(std::countr_zero(waiting_));
    waiting_ &= waiting_ - 1;
    return core; // stays locked, now by `core`
}

} // namespace gap8
