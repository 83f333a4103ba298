#pragma once
// What `run --trace-dir DIR` checks before it simulates, so that a trace that cannot be written fails at
// once rather than after the whole run: the currents the logger's ranges can store, the memory and disk
// the samples need, and the folder (created, locked against a second run, written to with a probe).
#include <cstdint>
#include <string>
#include <vector>

#include "sim/trace/folder_lock.h"

namespace gap8::trace {

/// Memory a run holds per sample of its power trace until the files are written (the sampler's energies,
/// the series, the trace's rows, the figure's points; measured, with a margin: traces/README.md).
inline constexpr uint64_t kRunTraceMemoryBytesPerSample = 400;
/// Disk the five files take per sample (power.rld, the two CSVs; the figure and report are small).
inline constexpr uint64_t kRunTraceDiskBytesPerSample = 300;
/// The logger's high range: |I| below this many amperes (1 nA steps in an int32).
inline constexpr double kLoggerHighRangeLimit_A = 2147483647 * 1e-9;

struct TracePreflightInputs {
    std::string dir;
    uint32_t sample_rate_Hz = 0;
    double min_simulated_s = 0;       ///< a lower bound of the run's simulated time (0: unknown)
    double fc_peak_A = 0;             ///< a bound of the FC/SoC domain's current (channel 1)
    double cl_peak_A = 0;             ///< a bound of the cluster domain's current (channel 2)
    uint64_t memory_budget_bytes = 0; ///< memory the samples may take (memory_budget_bytes() by default)
};

/// What the checks found that does not stop the run.
struct TracePreflight {
    FolderLock lock;          ///< held until the run's files are written
    uint64_t max_samples = 0; ///< the most samples the memory budget holds: the sampler's limit
};

/// The memory this process may still take: the host's available memory (MemAvailable), or what the
/// address-space limit (ulimit -v) leaves above the process's present size when that is less.
uint64_t memory_budget_bytes();

/// The checks, in order: the two currents against the logger's high range; the samples of the shortest
/// run this can be against the memory budget; DIR created (with its parents), locked (FolderLock), a probe
/// file written, flushed and removed there; the disk space free against the samples' files. Throws
/// TraceError naming what fails and what to lower.
TracePreflight preflight_run_traces(const TracePreflightInputs& in);

} // namespace gap8::trace
