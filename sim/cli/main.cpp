// gap8sim: the command line. Each subcommand lives in its own file.
#include <cstring>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "platform/gap8/soc.h"
#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/interrupt.h"
#include "sim/config/closest_name.h"
#include "sim/config/config.h"
#include "sim/loader/elf.h"

namespace {

constexpr const char* kHelp =
    "gap8sim: a cycle-approximate, event-driven simulator of the GreenWaves GAP8 SoC\n"
    "\n"
    "Usage: gap8sim <command> [options]\n"
    "\n"
    "Commands:\n"
    "  exec PROG.elf      run a RISC-V (RV32IMC) ELF on the fabric controller and summarise the run\n"
    "  print-config       print the fully resolved platform configuration (YAML)\n"
    "  trace info|convert|plot|synth|compare  read, convert, plot and compare power traces (RocketLogger\n"
    "                     .rld/.csv, tidy CSV, SVG; compare: a measured trace against a simulated one)\n"
    "  plan               per-layer MACs, bytes, L2 peaks and L1 tiling of a PULP-Dronet variant (--all: all "
    "8)\n"
    "  infer              run the exact int8 host reference of a PULP-Dronet variant on an image\n"
    "  run [RUN.yaml]     run a PULP-Dronet variant on the simulated GAP8: per-layer cycles, outputs, "
    "--check\n"
    "  regress record|check  the per-layer cycle regression of run files: record a baseline, check this\n"
    "                     build (and -p overrides) against it; exit 1 on a move beyond the tolerance\n"
    "  sweep SWEEP.yaml   run a design-space sweep of runs (-j N, --shard I/N), one row per point; sweep "
    "merge\n"
    "                     joins shards, sweep plot draws the Pareto fronts (sim/sweep/README.md)\n"
    "\n"
    "Options every command takes: --help (-h), --quiet (-q: no warnings; errors are always printed).\n"
    "exec, run, plan and print-config also take the platform's: --config FILE, -p PATH=VALUE, --opp,\n"
    "--fc-mhz, --cl-mhz, --vdd, --fc-vdd, --cl-vdd, --print-config.\n"
    "'gap8sim <command> --help' lists a command's options; 'gap8sim --version' prints the version and\n"
    "the commit it was built from.\n";

} // namespace

int main(int argc, char** argv) {
    using namespace gap8;
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::cout << kHelp;
        return argc < 2 ? cli::kExitUsage : 0;
    }
    if (!std::strcmp(argv[1], "--version")) {
        std::cout << cli::version_line() << "\n";
        return 0;
    }
    std::string command = argv[1];
    cli::install_interrupt_handlers();
    try {
        if (command == "exec") return cli::exec_command(argc - 1, argv + 1);
        if (command == "trace") return cli::trace_command(argc - 1, argv + 1);
        if (command == "print-config" || command == "--print-config")
            return cli::print_config_command(argc - 1, argv + 1);
        if (command == "plan") return cli::plan_command(argc - 1, argv + 1);
        if (command == "infer") return cli::infer_command(argc - 1, argv + 1);
        if (command == "run") return cli::run_command(argc - 1, argv + 1);
        if (command == "regress") return cli::regress_command(argc - 1, argv + 1);
        if (command == "sweep") return cli::sweep_command(argc - 1, argv + 1);
        const std::vector<std::string> commands = {"exec",  "print-config", "trace",   "plan",
                                                   "infer", "run",          "regress", "sweep"};
        const std::string near = config::closest_name(command, commands);
        std::cerr << "gap8sim: unknown command '" << command << "'"
                  << (near.empty() ? "" : " (did you mean " + near + "?)")
                  << "; 'gap8sim --help' lists the commands\n";
        return cli::kExitUsage;
    } catch (const config::ConfigError& e) {
        std::cerr << "gap8sim: configuration error: " << e.what() << "\n";
    } catch (const loader::ElfError& e) {
        std::cerr << "gap8sim: cannot load ELF: " << e.what() << "\n";
    } catch (const LoadError& e) {
        std::cerr << "gap8sim: cannot load program: " << e.what() << "\n";
    } catch (const boost::program_options::error& e) {
        std::cerr << "gap8sim " << command << ": " << e.what() << "\n";
    } catch (const std::bad_alloc&) {
        // The host ran out of memory (or hit ulimit -v): a clear error and a status, not an abort.
        std::cerr
            << "gap8sim " << command
            << ": out of memory: the host could not allocate what this command needs (a long run with a "
               "--trace-dir keeps every sample: lower --frames or --sample-rate, or raise the memory "
               "limit)\n";
    } catch (const std::exception& e) {
        std::cerr << "gap8sim: " << e.what() << "\n";
    }
    return cli::kExitUsage;
}
