#pragma once
// One registry of activity: every component registers its counters once, under a path such as
// `cluster/core3/stall/tcdm`, with a unit. A counter is either the component's own uint64_t, read
// where it lies (free in the hot loop: no callback per event), or a value computed on request for
// a time, such as the cycles a core spent asleep, settled up to that time. The report of `exec`,
// its --json and the power sampler all read this one registry.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sim/engine/time.h"

namespace gap8 {

enum class ActivityUnit : uint8_t {
    Count,  ///< events: instructions, accesses, misses, transfers
    Cycles, ///< cycles of the component's clock domain
    Bytes,
    Flag, ///< 0 or 1: a property of what is counted (e.g. a memory window is external)
};
const char* activity_unit_name(ActivityUnit unit);

struct ActivityCounter {
    using Compute = uint64_t (*)(const void* context, TimePs at);
    std::string path;
    ActivityUnit unit = ActivityUnit::Count;
    const uint64_t* value = nullptr; ///< the component's counter, or
    Compute compute = nullptr;       ///< a value computed for a time
    const void* context = nullptr;

    /// Its value at `at` (a counter's value is what it holds now; `at` matters to computed ones).
    uint64_t read(TimePs at) const { return value ? *value : compute(context, at); }
};

class ActivityRegistry {
  public:
    /// Registers `counter` (it must outlive the registry) under `path`; a path is registered once.
    void add(std::string path, ActivityUnit unit, const uint64_t* counter);
    /// Registers a value computed for a requested time.
    void add_computed(std::string path, ActivityUnit unit, ActivityCounter::Compute compute,
                      const void* context);

    std::span<const ActivityCounter> counters() const { return counters_; }
    /// The counter at `path`, or nullptr.
    const ActivityCounter* find(std::string_view path) const;
    /// The value at `path` (std::out_of_range if no counter is there).
    uint64_t value(std::string_view path, TimePs at = kTimeNever) const;
    /// The distinct names one level below `prefix` ("cluster" -> core0, core1, ..., dma), in
    /// registration order.
    std::vector<std::string> children(std::string_view prefix) const;

  private:
    void insert(ActivityCounter counter);

    std::vector<ActivityCounter> counters_;
    std::unordered_map<std::string, std::size_t> index_; ///< path -> position in counters_
};

} // namespace gap8
