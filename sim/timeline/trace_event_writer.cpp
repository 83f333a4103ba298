#include "sim/timeline/trace_event_writer.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace gap8::timeline {

std::string trace_event_us(TimePs ps) { return fmt::format("{}.{:06}", ps / 1000000, ps % 1000000); }

std::string json_string(const std::string& text) { return nlohmann::json(text).dump(); }

TraceEventWriter::TraceEventWriter(std::FILE* out, const std::string& process) : out_(out) {
    fmt::print(out_, "{{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n");
    begin_event();
    fmt::print(out_,
               "{{\"ph\":\"M\",\"pid\":1,\"tid\":0,\"name\":\"process_name\",\"args\":{{\"name\":{}}}}}",
               json_string(process));
}

void TraceEventWriter::begin_event() {
    if (events_++ > 0) fmt::print(out_, ",\n");
}

uint32_t TraceEventWriter::add_track(const std::string& name) {
    const uint32_t tid = next_tid_++;
    begin_event();
    fmt::print(out_,
               "{{\"ph\":\"M\",\"pid\":1,\"tid\":{},\"name\":\"thread_name\",\"args\":{{\"name\":{}}}}}", tid,
               json_string(name));
    begin_event();
    fmt::print(
        out_,
        "{{\"ph\":\"M\",\"pid\":1,\"tid\":{},\"name\":\"thread_sort_index\",\"args\":{{\"sort_index\":{}}}}}",
        tid, tid);
    return tid;
}

void TraceEventWriter::span(uint32_t tid, const std::string& name, const char* category, TimePs start,
                            TimePs end, const std::string& args) {
    begin_event();
    fmt::print(out_,
               "{{\"ph\":\"X\",\"pid\":1,\"tid\":{},\"name\":{},\"cat\":\"{}\",\"ts\":{},\"dur\":{}{}}}", tid,
               json_string(name), category, trace_event_us(start),
               trace_event_us(end > start ? end - start : 0), args.empty() ? "" : ",\"args\":" + args);
}

void TraceEventWriter::counter(const std::string& name, TimePs t,
                               const std::vector<std::pair<std::string, double>>& values) {
    begin_event();
    std::string args;
    for (const auto& [series, v] : values)
        args += fmt::format("{}{}:{}", args.empty() ? "" : ",", json_string(series), v);
    fmt::print(out_, "{{\"ph\":\"C\",\"pid\":1,\"tid\":0,\"name\":{},\"ts\":{},\"args\":{{{}}}}}",
               json_string(name), trace_event_us(t), args);
}

void TraceEventWriter::finish() {
    if (finished_) return;
    finished_ = true;
    fmt::print(out_, "\n]}}\n");
}

} // namespace gap8::timeline
