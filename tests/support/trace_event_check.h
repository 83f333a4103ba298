#pragma once
// A strict reader of Trace Event files (the JSON object form Perfetto and chrome://tracing open) for the
// tests: valid JSON, the fields each phase needs with their types, every span's track named, the spans of
// each track nested or one after the other, counters numeric. Times are turned back into ps.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gap8::test {

struct TeSpan {
    int64_t tid = 0;
    std::string name, category;
    uint64_t start_ps = 0, dur_ps = 0;
    nlohmann::json args;
    uint64_t end_ps() const { return start_ps + dur_ps; }
};

struct TeTrace {
    std::map<int64_t, std::string> tracks; ///< tid -> thread_name
    std::vector<TeSpan> spans;
    /// counter name -> (time ps, series -> value)
    std::map<std::string, std::vector<std::pair<uint64_t, std::map<std::string, double>>>> counters;

    /// The spans on the track named `track`.
    std::vector<TeSpan> on(const std::string& track) const;
};

class TraceEventError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

TeTrace read_trace_events_strict(const std::string& text);

} // namespace gap8::test
