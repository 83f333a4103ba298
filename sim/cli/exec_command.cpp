// gap8sim exec: run a RISC-V ELF on the fabric controller.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <unistd.h>
#include <vector>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "platform/gap8/load_params.h"
#include "platform/gap8/soc.h"
#include "sim/cli/commands.h"
#include "sim/cli/config_options.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/parse_options.h"
#include "sim/cli/run_report.h"
#include "sim/loader/elf.h"
#include "sim/trace/insn_trace.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

constexpr const char* kUsage =
    "Usage: gap8sim exec PROG.elf [options]\n"
    "Runs a RISC-V ELF on the simulated GAP8: it starts on the fabric controller, which may start\n"
    "the cluster. Prints the program's output (of every core) on stdout, then a summary on stderr\n"
    "(or everything as one JSON object on stdout with --json).\n"
    "Exit code: the program's, or 2 (bad input), 3 (unhandled trap on any core), 4 (--max-cycles),\n"
    "5 (deadlock: every core asleep, nothing pending).\n";

/// Writes the words between begin_signature and end_signature, one per line (Spike's +signature=).
void write_signature(const std::string& path, const loader::ElfImage& image, Bus& bus) {
    auto begin = image.symbol("begin_signature"), end = image.symbol("end_signature");
    if (!begin || !end)
        throw std::runtime_error(image.path + ": no begin_signature/end_signature symbols for --signature");
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    for (uint32_t a = *begin; a < *end; a += 4) {
        uint32_t w = 0;
        if (!bus.peek(a, 4, w))
            throw std::runtime_error(fmt::format("signature word at 0x{:08x} is not in RAM", a));
        out << fmt::format("{:08x}\n", w);
    }
}

} // namespace

int exec_command(int argc, char** argv) {
    std::string program, trace, signature;
    uint64_t max_cycles = 0;
    bool json = false;
    ConfigOptions config_options;
    po::options_description desc("Options");
    desc.add_options() //
        ("max-cycles", integer_option<uint64_t>(&max_cycles, "max-cycles", 1)->value_name("N"),
         "stop after N FC cycles, or the same time while the FC sleeps (default: no limit)") //
        ("trace", po::value(&trace)->value_name("insn[:FILE]"),
         "write an instruction trace of every core to FILE (default: stderr); columns in traces/README.md") //
        ("signature", po::value(&signature)->value_name("FILE"),
         "after the run, write the words from begin_signature to end_signature, one per line (8 hex "
         "digits)") //
        ("json", po::bool_switch(&json),
         "print the program's output and the summary as one JSON object on stdout");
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
    Gap8Params params = load_params(cfg);
    loader::ElfImage image = loader::read_elf(program);

    Gap8Soc soc(params, json ? nullptr : &std::cout);
    soc.load(image);

    std::vector<std::unique_ptr<InsnTrace>> tracers; // the FC's, then one per cluster core
    std::FILE* trace_file = nullptr;
    if (!trace.empty()) {
        std::string kind = trace.substr(0, trace.find(':'));
        if (kind != "insn") throw po::error("--trace: unknown trace kind '" + kind + "' (known: insn)");
        trace_file = stderr;
        if (trace.size() > 5) {
            trace_file = std::fopen(trace.substr(5).c_str(), "w");
            if (!trace_file) throw std::runtime_error("cannot write trace file " + trace.substr(5));
        }
        tracers.push_back(std::make_unique<InsnTrace>(trace_file, "fc", &image, soc.fc_domain()));
        soc.fc().set_tracer(tracers.back().get());
        Cluster& cl = soc.cluster();
        for (uint32_t i = 0; i < cl.cores(); ++i) {
            tracers.push_back(
                std::make_unique<InsnTrace>(trace_file, cl.core(i).name().c_str(), &image, cl.domain()));
            cl.core(i).set_tracer(tracers.back().get());
        }
    }

    // Progress on long runs, when a person is watching stderr.
    auto started = std::chrono::steady_clock::now();
    bool tty = isatty(STDERR_FILENO);
    bool shown = false;
    auto progress = [&](uint64_t cycles) {
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (!tty || s < 1.0) return;
        uint64_t insns = soc.fc().hart().stats.instructions();
        for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
            insns += soc.cluster().core(i).hart().stats.instructions();
        fmt::print(stderr,
                   "\r[gap8sim] {:.0f} M FC cycles{}, {:.0f} M instructions (all cores), {:.1f} MIPS ",
                   cycles / 1e6, soc.fc_sleeping() ? " (FC asleep)" : "", insns / 1e6, insns / 1e6 / s);
        shown = true;
    };
    RunResult result = soc.run(max_cycles ? max_cycles : UINT64_MAX, progress, 1ull << 24);
    if (shown) fmt::print(stderr, "\n");
    if (trace_file && trace_file != stderr) std::fclose(trace_file);

    if (!signature.empty()) write_signature(signature, image, soc.fc_bus());

    nlohmann::ordered_json report = run_report(soc, result, image);
    if (json) {
        std::cout << report.dump(2) << "\n";
    } else {
        std::cout.flush();
        if (result.fault)
            std::cerr << "gap8sim: " << fault_message(*result.fault, image, result.fault_core) << "\n";
        if (result.end == RunResult::End::Deadlock)
            std::cerr << "gap8sim: deadlock: every core sleeps on its event unit and no event is pending\n";
        if (result.end == RunResult::End::Limit)
            std::cerr << fmt::format("gap8sim: stopped after {} FC cycles (--max-cycles) at pc 0x{:08x}{}\n",
                                     result.fc_cycles, soc.fc().hart().pc,
                                     image.describe(soc.fc().hart().pc).empty()
                                         ? ""
                                         : " (" + image.describe(soc.fc().hart().pc) + ")");
        std::cerr << run_report_text(report);
    }
    switch (result.end) {
    case RunResult::End::Exited: return result.exit_code;
    case RunResult::End::Fault: return kExitFault;
    case RunResult::End::Limit: return kExitMaxCycles;
    case RunResult::End::Deadlock: return kExitDeadlock;
    case RunResult::End::Paused: // exec neither pauses nor sets breakpoints (a debugger will)
    case RunResult::End::Breakpoint: return kExitMaxCycles;
    }
    return 0;
}

} // namespace gap8::cli
