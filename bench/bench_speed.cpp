// Simulator speed benchmark (not a test): runs a target program with full timing and
// reports simulated instructions (FC and cluster cores) and cycles per host second.
// Usage: gap8sim_bench PROG.elf [repeats]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "platform/gap8/soc.h"
#include "sim/loader/elf.h"

int main(int argc, char** argv) {
    using namespace gap8;
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s PROG.elf [repeats]\n", argv[0]);
        return 2;
    }
    int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    loader::ElfImage image = loader::read_elf(argv[1]);
    Gap8Params params = load_params(default_config());
    std::vector<double> seconds;
    uint64_t insns = 0, cycles = 0, cluster_insns = 0;
    for (int r = 0; r < repeats; ++r) {
        std::ostringstream out;
        Gap8Soc soc(params, &out);
        soc.load(image);
        auto t0 = std::chrono::steady_clock::now();
        RunResult res = soc.run(UINT64_MAX);
        auto t1 = std::chrono::steady_clock::now();
        if (res.end != RunResult::End::Exited || res.exit_code != 0) {
            std::fprintf(stderr, "benchmark program did not exit cleanly\n");
            return 1;
        }
        seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
        insns = soc.fc().hart().stats.instructions();
        cycles = res.fc_cycles;
        cluster_insns = 0;
        for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
            cluster_insns += soc.cluster().core(i).hart().stats.instructions();
        if (r == 0) fmt::print("{}", out.str());
    }
    double best = *std::min_element(seconds.begin(), seconds.end());
    fmt::print("instructions {} cycles {} (CPI {:.3f})\n", insns, cycles, double(cycles) / double(insns));
    if (cluster_insns) fmt::print("cluster instructions {} (8 cores)\n", cluster_insns);
    fmt::print("best of {}: {:.3f} s host, {:.1f} MIPS (FC + cluster), {:.1f} M FC cycles/s\n", repeats, best,
               double(insns + cluster_insns) / best / 1e6, cycles / best / 1e6);
    return 0;
}
