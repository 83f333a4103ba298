#pragma once
// The event unit's three synchronisation resources as plain state machines: a hardware
// barrier, the dispatch FIFO and a hardware mutex. They know which cores are done or
// served and since which cycle; putting cores to sleep and waking them is the EventUnit's
// job (event_unit.h). Semantics follow the eu_v3 RTL (event_unit_flex hw_barrier_unit.sv,
// hw_dispatch.sv, hw_mutex_unit.sv) and GVSoC's eu_v3_impl.cpp, where they agree.
#include <cstdint>
#include <optional>
#include <vector>

namespace gap8 {

/// One hardware barrier: TRIGGER_MASK, STATUS and TARGET_MASK (core masks).
class EuBarrier {
  public:
    uint32_t trigger_mask() const { return trigger_mask_; }
    uint32_t status() const { return status_; }
    uint32_t target_mask() const { return target_mask_; }

    // Each change returns true when it completes the barrier: TRIGGER_MASK is not 0 and
    // STATUS equals it (the RTL's barrier_matched). STATUS is then back to 0 and
    // fire_cycle() is the cycle of the latest change of the round (the last arrival).
    bool arrive(uint32_t cores, uint64_t cycle);
    bool write_trigger_mask(uint32_t mask, uint64_t cycle);
    bool write_status(uint32_t status, uint64_t cycle); ///< GVSoC allows it (the RTL ignores it)
    bool write_target_mask(uint32_t mask, uint64_t cycle);
    uint64_t fire_cycle() const { return fire_cycle_; }

  private:
    bool changed(uint64_t cycle);

    uint32_t trigger_mask_ = 0;
    uint32_t status_ = 0;
    uint32_t target_mask_ = 0;
    uint64_t round_cycle_ = 0; ///< latest change since the last completion
    uint64_t fire_cycle_ = 0;
};

/// The dispatch FIFO: a ring of `depth` entries, each with a value and the cores of the team
/// (TEAM_CONFIG at push time) that have not read it yet; one read pointer per core. A pop
/// skips the entries that are not for its core. A push never stalls: as in the RTL ("no
/// overflow management") and GVSoC, it overwrites the entry at the write pointer even if
/// some of its cores have not read it yet (an overflow; their value is lost).
class EuDispatchFifo {
  public:
    struct Value {
        uint32_t value = 0;
        uint64_t push_cycle = 0;
    };
    struct PushResult {
        uint32_t delivered = 0; ///< waiting cores that take the pushed value
        bool overflow = false;
    };

    EuDispatchFifo(uint32_t depth, uint32_t nb_cores);

    uint32_t team() const { return team_; }
    void set_team(uint32_t core_mask) { team_ = core_mask & all_cores_; }

    /// Core `core`'s next value, or nothing yet (the core then waits for a push).
    std::optional<Value> pop(uint32_t core);
    /// Pushes `value` for the current team at `cycle`. `waiting`: the cores blocked in pop();
    /// those of the team take this value, the others step over it and keep waiting.
    PushResult push(uint32_t value, uint64_t cycle, uint32_t waiting);

  private:
    struct Entry {
        uint32_t value = 0;
        uint32_t unread = 0; ///< team cores that have not popped it
        uint64_t push_cycle = 0;
    };
    uint32_t next(uint32_t index) const { return index + 1 == entries_.size() ? 0 : index + 1; }

    std::vector<Entry> entries_;
    std::vector<uint32_t> read_index_; ///< per core
    uint32_t write_index_ = 0;
    uint32_t team_ = 0;
    uint32_t all_cores_;
};

/// One hardware mutex. A read locks it, a write unlocks it and leaves a 32-bit message that
/// the next lock returns. When it is unlocked with cores waiting, it goes straight to the
/// lowest-numbered one (find-first-one in the RTL; GVSoC does the same), not in request order.
class EuMutex {
  public:
    /// True if `core` takes the mutex now; false if it is queued behind the holder.
    bool lock(uint32_t core);
    /// Unlocks at `cycle` with `message`; returns the waiting core the mutex goes to, if any.
    std::optional<uint32_t> unlock(uint32_t message, uint64_t cycle);

    bool locked() const { return locked_; }
    uint32_t message() const { return message_; }
    uint64_t free_since_cycle() const { return free_since_cycle_; }

  private:
    bool locked_ = false;
    uint32_t waiting_ = 0; ///< core mask
    uint32_t message_ = 0;
    uint64_t free_since_cycle_ = 0;
};

} // namespace gap8
