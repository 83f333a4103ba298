// libFuzzer target: the RLD reader must turn any input into rows or an RldError, never a crash,
// a sanitizer report, a hang or an allocation the file size does not justify; the statistics of
// `trace info` of a file that opens are finite, and it converts in blocks a writer can hold.
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sim/trace/rld_format.h"
#include "sim/trace/rld_reader.h"
#include "sim/trace/trace_stats.h"

namespace {
bool finite(const gap8::trace::SeriesStats& s) {
    return std::isfinite(s.min) && std::isfinite(s.max) && std::isfinite(s.mean());
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace gap8::trace;
    try {
        auto in = std::make_unique<std::istringstream>(std::string((const char*)data, size));
        RldReader reader(std::move(in), size, "fuzz.rld");
        std::vector<int64_t> row;
        uint64_t rows = 0;
        while (reader.next_row(row)) {
            for (size_t k = 0; k < reader.info().binary_count(); ++k)
                if (row[k] != 0 && row[k] != 1) std::abort();
            ++rows;
        }
        // A file that opens holds exactly the samples its header claims (a sample count near 2^64 once
        // wrapped the block count check and opened with none).
        if (rows != reader.counts().sample_count) std::abort();
        // `trace convert` writes it in blocks a writer can hold (its own, or the logger's 1 s block).
        const uint32_t block = writable_block_size(reader.info());
        if (block < 1 || block > kMaxWriterBlockSize) std::abort();
        if (reader.info().channels.size() != row.size() && rows) std::abort();
        // What `trace info` prints of a file that opens is finite: no inf or nan from any scale or value.
        RldReader again(std::make_unique<std::istringstream>(std::string((const char*)data, size)), size,
                        "fuzz.rld");
        TraceStats stats = compute_stats(again);
        for (const auto& s : stats.channels)
            if (!finite(s)) std::abort();
        for (const auto& s : stats.derived)
            if (!finite(s)) std::abort();
        for (double e : stats.energy_J)
            if (!std::isfinite(e)) std::abort();
        if (!std::isfinite(stats.duration_s) || !std::isfinite(again.info().sample_period_s())) std::abort();
    } catch (const RldError&) {
        // the expected outcome for most inputs
    }
    return 0;
}
