#pragma once
// The Trace Event format (the JSON object form: {"traceEvents": [...]}) that Perfetto and chrome://tracing
// open, written as the simulation streams: metadata naming each track, complete spans ("X": ts and dur),
// and counters ("C"). Times are µs with six decimals (whole ps). Events need not be in time order (the
// viewers sort them); spans on one track nest or follow one another (the writers keep to it).
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sim/engine/time.h"

namespace gap8::timeline {

class TraceEventWriter {
  public:
    /// Writes to `out` (not owned), one process named `process`.
    TraceEventWriter(std::FILE* out, const std::string& process);

    /// A track (a thread of the process) named `name`, shown in the order of the calls; returns its tid.
    uint32_t add_track(const std::string& name);
    /// A span [start, end) named `name` of category `category` on track `tid`; `args` is a JSON object's
    /// text ("" for none).
    void span(uint32_t tid, const std::string& name, const char* category, TimePs start, TimePs end,
              const std::string& args = "");
    /// A counter track `name` with these series' values from `t` on.
    void counter(const std::string& name, TimePs t,
                 const std::vector<std::pair<std::string, double>>& values);
    /// Closes the array and the object.
    void finish();
    uint64_t events() const { return events_; }

  private:
    void begin_event();

    std::FILE* out_;
    uint32_t next_tid_ = 1;
    uint64_t events_ = 0;
    bool finished_ = false;
};

/// `ps` as the format's µs: "12.000345".
std::string trace_event_us(TimePs ps);
/// `text` as a JSON string literal, quotes included.
std::string json_string(const std::string& text);

} // namespace gap8::timeline
