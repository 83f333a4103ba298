#include "tests/support/trace_event_check.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace gap8::test {

std::vector<TeSpan> TeTrace::on(const std::string& track) const {
    std::vector<TeSpan> v;
    for (const TeSpan& s : spans)
        if (tracks.count(s.tid) && tracks.at(s.tid) == track) v.push_back(s);
    return v;
}

namespace {

uint64_t ps_of(const nlohmann::json& us, const std::string& where) {
    if (!us.is_number()) throw TraceEventError(where + ": not a number");
    const double v = us.get<double>();
    if (v < 0) throw TraceEventError(where + ": negative");
    return uint64_t(std::llround(v * 1e6));
}

} // namespace

TeTrace read_trace_events_strict(const std::string& text) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw TraceEventError(std::string("not JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("traceEvents") || !j["traceEvents"].is_array())
        throw TraceEventError("no traceEvents array");
    TeTrace t;
    std::size_t i = 0;
    for (const nlohmann::json& e : j["traceEvents"]) {
        const std::string where = fmt::format("event {}", i++);
        if (!e.is_object()) throw TraceEventError(where + ": not an object");
        for (const char* k : {"ph", "pid", "tid", "name"})
            if (!e.contains(k)) throw TraceEventError(where + ": no " + k);
        if (!e["ph"].is_string() || !e["name"].is_string() || !e["pid"].is_number_integer() ||
            !e["tid"].is_number_integer())
            throw TraceEventError(where + ": ph, name, pid or tid of the wrong type");
        const std::string ph = e["ph"], name = e["name"];
        const int64_t tid = e["tid"];
        if (ph == "M") {
            if (!e.contains("args") || !e["args"].is_object())
                throw TraceEventError(where + ": M without args");
            if (name == "thread_name") {
                if (!e["args"].contains("name") || !e["args"]["name"].is_string())
                    throw TraceEventError(where + ": thread_name without a name");
                if (t.tracks.count(tid)) throw TraceEventError(where + ": track named twice");
                t.tracks[tid] = e["args"]["name"];
            }
        } else if (ph == "X") {
            if (!e.contains("ts") || !e.contains("dur"))
                throw TraceEventError(where + ": X without ts or dur");
            TeSpan s{tid,
                     name,
                     e.value("cat", ""),
                     ps_of(e["ts"], where + " ts"),
                     ps_of(e["dur"], where + " dur"),
                     e.value("args", nlohmann::json::object())};
            t.spans.push_back(s);
        } else if (ph == "C") {
            if (!e.contains("ts") || !e.contains("args") || !e["args"].is_object() || e["args"].empty())
                throw TraceEventError(where + ": C without ts or args");
            std::map<std::string, double> values;
            for (const auto& [k, v] : e["args"].items()) {
                if (!v.is_number()) throw TraceEventError(where + ": counter " + k + " is not a number");
                values[k] = v.get<double>();
            }
            t.counters[name].push_back({ps_of(e["ts"], where + " ts"), values});
        } else {
            throw TraceEventError(where + ": unexpected phase " + ph);
        }
    }
    // Every span on a named track; on one track, spans nest or follow one another.
    std::map<int64_t, std::vector<TeSpan>> by_track;
    for (const TeSpan& s : t.spans) {
        if (!t.tracks.count(s.tid))
            throw TraceEventError(fmt::format("span {} on the unnamed track {}", s.name, s.tid));
        by_track[s.tid].push_back(s);
    }
    for (auto& [tid, spans] : by_track) {
        std::stable_sort(spans.begin(), spans.end(), [](const TeSpan& a, const TeSpan& b) {
            return a.start_ps != b.start_ps ? a.start_ps < b.start_ps : a.dur_ps > b.dur_ps;
        });
        std::vector<const TeSpan*> open;
        for (const TeSpan& s : spans) {
            while (!open.empty() && open.back()->end_ps() <= s.start_ps)
                open.pop_back();
            if (!open.empty() && s.end_ps() > open.back()->end_ps())
                throw TraceEventError(fmt::format(
                    "track {}: span {} [{}, {}) overlaps {} [{}, {}) without nesting", t.tracks[tid], s.name,
                    s.start_ps, s.end_ps(), open.back()->name, open.back()->start_ps, open.back()->end_ps()));
            open.push_back(&s);
        }
    }
    return t;
}

} // namespace gap8::test
