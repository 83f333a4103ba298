// Simulator speed benchmark (not a test): runs a target program with full timing N times and
// reports simulated instructions (the FC's plus every cluster core's) per second of host CPU
// time spent in run(), with the spread over the runs, and the wall time beside it.
// Usage: gap8sim_bench PROG.elf [runs]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "platform/gap8/soc.h"
#include "sim/loader/elf.h"

namespace {

/// Seconds on `clock` (CLOCK_THREAD_CPUTIME_ID: CPU time of this thread; CLOCK_MONOTONIC: wall).
double seconds_on(clockid_t clock) {
    timespec t{};
    clock_gettime(clock, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

/// Minimum, median and maximum of a sample.
struct Spread {
    double min, median, max;
};

Spread spread_of(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    double median = n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
    return {v.front(), median, v.back()};
}

/// The 1-minute load average, or -1 where the host does not tell.
double load_average_1min() {
    double load[1];
    return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

} // namespace

int main(int argc, char** argv) {
    using namespace gap8;
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s PROG.elf [runs]\n", argv[0]);
        return 2;
    }
    int runs = argc > 2 ? std::atoi(argv[2]) : 5;
    if (runs < 1) runs = 1;
    loader::ElfImage image = loader::read_elf(argv[1]);
    Gap8Params params = load_params(default_config());
    const double load_before = load_average_1min();
    std::vector<double> cpu_s, wall_s;
    uint64_t fc_insns = 0, cluster_insns = 0, fc_cycles = 0;
    for (int r = 0; r < runs; ++r) {
        std::ostringstream out;
        Gap8Soc soc(params, &out);
        soc.load(image);
        // Only run() is timed: building the SoC and loading the ELF are <1 % of the process (callgrind).
        // The simulator is single-threaded, so this thread's CPU time is the simulation's CPU time;
        // it excludes the time the thread waited for a host core, which the wall time includes.
        const double c0 = seconds_on(CLOCK_THREAD_CPUTIME_ID), w0 = seconds_on(CLOCK_MONOTONIC);
        RunResult res = soc.run(UINT64_MAX);
        const double c1 = seconds_on(CLOCK_THREAD_CPUTIME_ID), w1 = seconds_on(CLOCK_MONOTONIC);
        if (res.end != RunResult::End::Exited || res.exit_code != 0) {
            std::fprintf(stderr, "benchmark program did not exit cleanly\n");
            return 1;
        }
        cpu_s.push_back(c1 - c0);
        wall_s.push_back(w1 - w0);
        fc_insns = soc.fc().hart().stats.instructions();
        fc_cycles = res.fc_cycles;
        cluster_insns = 0;
        for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
            cluster_insns += soc.cluster().core(i).hart().stats.instructions();
        if (r == 0) fmt::print("{}", out.str());
    }
    const double insns = double(fc_insns + cluster_insns);
    const Spread cpu = spread_of(cpu_s), wall = spread_of(wall_s);
    fmt::print("instructions {} FC + {} cluster cores = {}; FC cycles {}\n", fc_insns, cluster_insns,
               fc_insns + cluster_insns, fc_cycles);
    fmt::print("{} runs, CPU time of run()  min {:.3f} median {:.3f} max {:.3f} s\n", runs, cpu.min,
               cpu.median, cpu.max);
    fmt::print("{} runs, wall time of run() min {:.3f} median {:.3f} max {:.3f} s\n", runs, wall.min,
               wall.median, wall.max);
    // MIPS from CPU time: the slowest run gives the low figure, the fastest the high one.
    fmt::print("MIPS (all cores, per CPU second) median {:.1f} (range {:.1f}-{:.1f}); M FC cycles/s median "
               "{:.1f}\n",
               insns / cpu.median / 1e6, insns / cpu.max / 1e6, insns / cpu.min / 1e6,
               double(fc_cycles) / cpu.median / 1e6);
    fmt::print("host load average (1 min) {:.2f} before, {:.2f} after\n", load_before, load_average_1min());
    return 0;
}
