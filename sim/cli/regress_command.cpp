// gap8sim regress record|check: the per-layer cycle regression of any run files (sim/regress/README.md);
// record is regress_record.cpp, check regress_check.cpp.
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "sim/cli/commands.h"
#include "sim/cli/exit_codes.h"
#include "sim/config/closest_name.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

constexpr const char* kUsage =
    "Usage: gap8sim regress record RUN.yaml... -o BASELINE.json [--metrics LIST]\n"
    "       gap8sim regress check BASELINE.json [--run NAME]... [--tolerance METRIC=PCT]... [--junit FILE]\n"
    "                             [-p PATH=VALUE]... [--opp NAME|FILE] [--config FILE] [--fc-mhz F] ...\n"
    "The per-layer cycle regression of your own runs (sim/regress/README.md). record runs each run file as\n"
    "'gap8sim run RUN.yaml' does and keeps, per layer of every frame, the metrics: cluster_cycles,\n"
    "fc_cycles, dma_bytes (L2 -> L1 plus L1 -> L2), l3_bytes and energy_uJ, with this build's version and\n"
    "commit, each run file's path relative to the baseline and the SHA-256 of it and of the model, input\n"
    "and operating-point files it names. check runs the same runs again on this build, with the options\n"
    "given over the run files, and prints a per-layer diff of every value that moved beyond its tolerance\n"
    "(a percentage of the baseline value; cycles and bytes exact, energy_uJ 0.1 %, unless --tolerance).\n"
    "'gap8sim regress record --help' and 'gap8sim regress check --help' list the options.\n"
    "\n"
    "Exit status: 0 recorded, or nothing moved beyond the tolerance; 1 something did (the diff names the\n"
    "run and the layer), or a run failed (a fault, a deadlock, a run file's check or expected mismatch);\n"
    "2 bad command line, baseline, run file or configuration, and every check that would pass vacuously:\n"
    "a baseline with no runs or a run with no layers, a run file naming an unknown network, a --run that\n"
    "selects nothing, a check that compared nothing; a run file or an input changed since the record; 130\n"
    "SIGINT or SIGTERM.\n";

} // namespace

int regress_command(int argc, char** argv) {
    const std::vector<std::string> subcommands = {"record", "check"};
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        std::cout << kUsage;
        return argc < 2 ? kExitUsage : 0;
    }
    const std::string sub = argv[1];
    if (sub == "record") return regress_record(argc - 1, argv + 1);
    if (sub == "check") return regress_check(argc - 1, argv + 1);
    const std::string near = config::closest_name(sub, subcommands);
    throw po::error(fmt::format("unknown subcommand '{}'{}: record or check\n{}", sub,
                                near.empty() ? "" : " (did you mean " + near + "?)", kUsage));
}

} // namespace gap8::cli
