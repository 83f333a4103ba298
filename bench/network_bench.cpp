// Network speed benchmark (not a test): one inference of a variant with `gap8sim run`'s defaults (synthetic
// image and parameters, planner tiles, 8 cores, the default clocks), N times; reports the host CPU time of
// the simulation (Gap8Soc::run) and of the whole run_network call (image, parameters, plan included), and the
// simulated instructions per second.
// With SPS > 0 the power trace is sampled at SPS (run --trace-dir's sampler: a registry read per sample);
// the per-layer energies are always computed.
// With SPS "compare" the runs alternate without and with a 64 kSps trace in one process (the same host state
// for both: a host whose speed differs from process to process would otherwise decide), and the ratio of the
// medians is the sampler's cost.
// Usage: gap8sim_network_bench resblock|depthwise GAMMA bypass|nobypass [runs] [SPS|compare]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"

namespace {

double thread_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

} // namespace

int main(int argc, char** argv) {
    using namespace gap8;
    if (argc < 4) {
        std::fprintf(stderr, "usage: %s resblock|depthwise GAMMA bypass|nobypass [runs] [SPS]\n", argv[0]);
        return 2;
    }
    const int runs = std::max(1, argc > 4 ? std::atoi(argv[4]) : 3);
    run::RunSpec spec;
    const std::string by = argv[3];
    spec.variant = net::make_variant(argv[1], std::atof(argv[2]), by == "bypass", by == "nobypass");
    spec.platform = load_params(default_config());
    const bool compare = argc > 5 && std::string(argv[5]) == "compare";
    spec.sample_rate_Hz = argc > 5 && !compare ? static_cast<uint32_t>(std::atoi(argv[5])) : 0;
    if (compare) {
        std::vector<double> off, on;
        size_t samples = 0;
        for (int i = 0; i < runs; ++i)
            for (const uint32_t rate : {0u, 64000u}) {
                spec.sample_rate_Hz = rate;
                const run::NetworkRunResult c = run::run_network(spec);
                (rate ? on : off).push_back(c.sim_cpu_seconds);
                if (rate) samples = c.power_series.samples();
            }
        std::sort(off.begin(), off.end());
        std::sort(on.begin(), on.end());
        const double m_off = off[off.size() / 2], m_on = on[on.size() / 2];
        fmt::print("{} {}: {} runs each, alternating; simulation (Gap8Soc::run) median {:.3f} s CPU without "
                   "a trace, "
                   "{:.3f} s with {} samples at 64 kSps: {:+.1f} %\n",
                   argv[1], argv[2], runs, m_off, m_on, samples, (m_on / m_off - 1) * 100);
        return 0;
    }
    std::vector<double> sim_s, total_s;
    run::NetworkRunResult r;
    for (int i = 0; i < runs; ++i) {
        const double t0 = thread_seconds();
        r = run::run_network(spec);
        total_s.push_back(thread_seconds() - t0);
        sim_s.push_back(r.sim_cpu_seconds);
        if (!r.network_ended) {
            std::fprintf(stderr, "the run did not finish\n");
            return 1;
        }
    }
    std::sort(sim_s.begin(), sim_s.end());
    std::sort(total_s.begin(), total_s.end());
    const double sim_median = sim_s[sim_s.size() / 2], total_median = total_s[total_s.size() / 2];
    fmt::print("{}: {} runs; simulated {} instructions, {} cluster cycles per inference; power trace: {}\n",
               r.net.id, runs, r.instructions, r.frames[0].cluster_cycles,
               spec.sample_rate_Hz
                   ? fmt::format("{} samples at {} Sps", r.power_series.samples(), spec.sample_rate_Hz)
                   : std::string("off"));
    fmt::print("  simulation (Gap8Soc::run): median {:.3f} s CPU (min {:.3f}, max {:.3f}), {:.1f} MIPS\n",
               sim_median, sim_s.front(), sim_s.back(), double(r.instructions) / sim_median * 1e-6);
    fmt::print("  whole run_network:         median {:.3f} s CPU (min {:.3f}, max {:.3f})\n", total_median,
               total_s.front(), total_s.back());
    return 0;
}
