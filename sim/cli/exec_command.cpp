// gap8sim exec: run a RISC-V ELF on the fabric controller (sim/session/exec_session.h does the run).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <unistd.h>
#include <vector>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "platform/gap8/load_params.h"
#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/config_options.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/gdb_option.h"
#include "sim/cli/interrupt.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/observer_options.h"
#include "sim/cli/parse_options.h"
#include "sim/cli/progress_line.h"
#include "sim/cli/run_status.h"
#include "sim/session/exec_session.h"
#include "sim/session/run_report.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

constexpr const char* kUsage =
    "Usage: gap8sim exec PROG.elf [options]\n"
    "Runs a RISC-V ELF on the simulated GAP8: it starts on the fabric controller, which may start\n"
    "the cluster. Prints the program's output (of every core) on stdout, then a summary on stderr\n"
    "(or everything as one JSON object on stdout with --json).\n"
    "Exit status: 0 when the program exits with 0; the program's exit code when it is 1 or 6..125;\n"
    "1 for any other nonzero exit code (2..5, 126..255, >= 256: the summary gives the code);\n"
    "2 bad command line, configuration or input file; 3 a core stopped on an unhandled trap or a bad\n"
    "DMA command; 4 --max-cycles reached; 5 deadlock (every core asleep, nothing pending);\n"
    "130 interrupted by SIGINT or SIGTERM (the run stops, the summary is printed, output files are whole),\n"
    "or killed from GDB (--gdb, then `kill`).\n";

/// --trace insn[:FILE]: the trace's file, "" for stderr.
std::string insn_trace_file(const std::string& trace) {
    const std::string kind = trace.substr(0, trace.find(':'));
    if (kind != "insn") throw po::error("--trace: unknown trace kind '" + kind + "' (known: insn)");
    return trace.size() > 5 ? trace.substr(5) : std::string();
}

/// --regions, each value NAME=PREFIX,...[;...].
std::vector<CodeRegionSpec> region_specs(const std::vector<std::string>& regions) {
    std::vector<CodeRegionSpec> specs;
    try {
        for (const std::string& text : regions)
            for (CodeRegionSpec& s : parse_code_region_specs(text))
                specs.push_back(std::move(s));
    } catch (const CodeRegionError& e) {
        throw po::error(std::string("--regions: ") + e.what());
    }
    return specs;
}

/// The messages on stderr before the summary: a fault, a deadlock, the limit, an interrupt.
void print_end(const session::ExecResult& r, bool killed_by_gdb) {
    const RunResult& run = r.run;
    if (run.fault) std::cerr << "gap8sim: " << r.fault_text << "\n";
    if (run.end == RunResult::End::Deadlock)
        std::cerr << "gap8sim: deadlock: every core sleeps on its event unit and no event is pending\n";
    if (run.end == RunResult::End::Limit)
        std::cerr << fmt::format("gap8sim: stopped after {} FC cycles (--max-cycles) at {}\n", run.fc_cycles,
                                 r.fc_at);
    if (run.end == RunResult::End::Interrupted && killed_by_gdb)
        std::cerr << fmt::format("gap8sim: killed by GDB after {} FC cycles, FC at {}\n", run.fc_cycles,
                                 r.fc_at);
    else if (run.end == RunResult::End::Interrupted)
        std::cerr << fmt::format("gap8sim: interrupted ({}) after {} FC cycles, FC at {}\n",
                                 strsignal(InterruptibleRun::signal_caught()), run.fc_cycles, r.fc_at);
}

} // namespace

int exec_command(int argc, char** argv) {
    std::string program, trace, signature, gdb_address;
    std::vector<std::string> regions;
    uint64_t max_cycles = 0;
    bool json = false;
    ConfigOptions config_options;
    ObserverOptions observer_options;
    po::options_description desc("Options");
    desc.add_options() //
        ("max-cycles", integer_option<uint64_t>(&max_cycles, "max-cycles", 1)->value_name("N"),
         "stop after N FC cycles (N >= 1), or the same time while the FC sleeps (default: no limit)") //
        ("trace", po::value(&trace)->value_name("insn[:FILE]"),
         "write an instruction trace of every core to FILE (default: stderr); columns in traces/README.md") //
        ("signature", po::value(&signature)->value_name("FILE"),
         "after the run, write the words from begin_signature to end_signature, one per line (8 hex "
         "digits)") //
        ("regions", po::value(&regions)->composing()->value_name("NAME=PREFIX,...[;...]"),
         "count every core's cycles by code region: the functions whose names start with a PREFIX, e.g. "
         "'im2col=pulp_nn_im2col,pulp_nn_zero_mem;matmul=pulp_nn_matmul' (the rest is 'other'); may be given "
         "more than once") //
        ("json", po::bool_switch(&json),
         "print the program's output and the summary as one JSON object on stdout") //
        ("gdb", po::value(&gdb_address)->value_name("[HOST:]PORT"), kGdbHelp);
    observer_options.add_to(desc);
    config_options.add_to(desc);
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {"program"}, vm, kUsage)) return 0;
    if (vm.count("program")) program = vm["program"].as<std::string>();

    config::Config cfg = config_options.resolve();
    if (config_options.print_config) {
        std::cout << cfg.dump_yaml();
        return 0;
    }
    if (program.empty()) {
        std::cerr << "gap8sim exec: no program given\n" << kUsage;
        return kExitUsage;
    }
    session::ExecRequest request;
    request.program = program;
    request.platform = load_params(cfg);
    request.max_fc_cycles = max_cycles;
    request.program_output = json ? nullptr : &std::cout;
    request.signature = signature;
    request.regions = region_specs(regions);
    if (!trace.empty()) request.insn_trace = insn_trace_file(trace);
    request.observers = observer_options.request();

    // Progress on long runs, when a person is watching stderr.
    ProgressLine line;
    auto progress = [&](const session::ExecProgress& p) {
        line.update([&](double s) {
            return fmt::format("{:.0f} M FC cycles{}, {:.0f} M instructions (all cores), {:.1f} MIPS ",
                               p.fc_cycles / 1e6, p.fc_asleep ? " (FC asleep)" : "", p.instructions / 1e6,
                               p.instructions / 1e6 / s);
        });
    };
    // --gdb listens from here: an address it cannot use is an error before anything runs.
    const std::unique_ptr<session::GdbSession> gdb = gdb_session(vm, gdb_address);
    // SIGINT/SIGTERM stop the simulation after the current instruction; the summary says how far it got.
    auto interruptible = [&gdb](Gap8Soc& soc) -> std::shared_ptr<void> {
        auto interrupt = std::make_shared<InterruptibleRun>(soc.scheduler(), soc.fc().hart().clock);
        if (!gdb) return interrupt;
        return std::make_shared<std::pair<std::shared_ptr<void>, std::shared_ptr<void>>>(interrupt,
                                                                                         gdb->attach(soc));
    };
    session::ExecResult result;
    try {
        result = session::exec_program(request, progress, interruptible);
    } catch (const CodeRegionError& e) { // a region the ELF's symbols refuse
        throw po::error(std::string("--regions: ") + e.what());
    }
    line.keep();

    // The run's own message and status come first; a failure to write an output changes the status only
    // of a run that otherwise succeeded.
    const int status = exit_status(result.run);
    nlohmann::ordered_json report = with_build_info(result.report);
    report["status"] = status;
    if (result.run.end == RunResult::End::Interrupted)
        report["signal"] =
            gdb && gdb->killed() ? "killed by GDB" : strsignal(InterruptibleRun::signal_caught());
    if (json) {
        std::cout << report.dump(2) << "\n";
    } else {
        std::cout.flush();
        print_end(result, gdb && gdb->killed());
        std::cerr << session::run_report_text(report);
        if (!result.top_functions.empty()) std::cerr << top_functions_text(result.top_functions);
    }
    for (const std::string& e : result.output_errors)
        std::cerr << "gap8sim: " << e << "\n";
    return result.output_errors.empty() || status != 0 ? status : kExitUsage;
}

} // namespace gap8::cli
