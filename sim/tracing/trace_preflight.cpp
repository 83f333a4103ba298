#include "sim/tracing/trace_preflight.h"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "sim/trace/atomic_file.h"
#include "sim/trace/power_trace.h"

namespace gap8::trace {

namespace {

/// Bytes the probe writes (and flushes): enough for a full filesystem to refuse it.
constexpr size_t kProbeBytes = 4096;

std::string gb(double bytes) { return fmt::format("{:.3g} GB", bytes / 1e9); }

/// The process's address space now (what ulimit -v limits), bytes.
uint64_t address_space_bytes() {
    std::ifstream statm("/proc/self/statm");
    uint64_t size = 0;
    if (!(statm >> size)) return 0;
    return size * uint64_t(sysconf(_SC_PAGESIZE));
}

/// MemAvailable of /proc/meminfo (what the kernel can give without swapping), else the physical memory.
uint64_t available_memory_bytes() {
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    uint64_t kB = 0;
    std::string unit;
    while (meminfo >> key >> kB >> unit)
        if (key == "MemAvailable:") return kB * 1024;
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    return pages > 0 && page > 0 ? uint64_t(pages) * uint64_t(page) : UINT64_MAX;
}

void check_current(double peak_A, const char* domain, const char* channel) {
    if (peak_A < kLoggerHighRangeLimit_A) return;
    throw TraceError(fmt::format(
        "the {} domain can draw up to {:.4g} A at this operating point (the power model's bound), beyond "
        "the logger's high range (|I| < {:.4g} A) that channel {} stores: lower "
        "power.calibration.dynamic_scale, the supply (--vdd) or the clocks",
        domain, peak_A, kLoggerHighRangeLimit_A, channel));
}

} // namespace

uint64_t memory_budget_bytes() {
    uint64_t budget = available_memory_bytes();
    struct rlimit lim;
    if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) {
        const uint64_t used = address_space_bytes();
        budget = std::min<uint64_t>(budget, lim.rlim_cur > used ? lim.rlim_cur - used : 0);
    }
    return budget;
}

TracePreflight preflight_run_traces(const TracePreflightInputs& in) {
    check_current(in.fc_peak_A, "FC/SoC", "1");
    check_current(in.cl_peak_A, "cluster", "2");

    const uint64_t budget = in.memory_budget_bytes ? in.memory_budget_bytes : memory_budget_bytes();
    const uint64_t max_samples = budget / kRunTraceMemoryBytesPerSample;
    const double min_samples = std::floor(in.min_simulated_s * in.sample_rate_Hz);
    if (min_samples > double(max_samples))
        throw TraceError(fmt::format(
            "the run lasts at least {:.3g} s simulated, {:.3g} samples at {} Sps, which take "
            "about {} of memory while it runs; this host allows {} ({} samples): lower --sample-rate or "
            "--frames, or raise --cl-mhz",
            in.min_simulated_s, min_samples, in.sample_rate_Hz,
            gb(min_samples * kRunTraceMemoryBytesPerSample), gb(double(budget)), max_samples));

    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(in.dir, ec);
    if (ec) throw TraceError("cannot create the folder: " + ec.message());
    if (!fs::is_directory(in.dir, ec))
        throw TraceError("cannot create the folder: a file of that name is in the way");
    FolderLock lock(in.dir);
    {
        AtomicFile probe(in.dir + "/.gap8sim-probe");
        probe.write(std::string(kProbeBytes, '\n'));
        probe.flush();
        probe.discard();
    }
    struct statvfs fs_info;
    if (::statvfs(in.dir.c_str(), &fs_info) == 0) {
        const double free_bytes = double(fs_info.f_bavail) * double(fs_info.f_frsize);
        const double need = min_samples * kRunTraceDiskBytesPerSample;
        if (need > free_bytes)
            throw TraceError(fmt::format("the trace files need at least {} ({:.3g} samples), the filesystem "
                                         "has {} free: lower --sample-rate or --frames, or free space",
                                         gb(need), min_samples, gb(free_bytes)));
    }
    return {std::move(lock), max_samples};
}

} // namespace gap8::trace
