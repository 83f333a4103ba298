// gap8sim exec: run a RISC-V ELF on the fabric controller.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>
#include <vector>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "platform/gap8/elf_code_regions.h"
#include "platform/gap8/load_params.h"
#include "platform/gap8/soc.h"
#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/config_options.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/interrupt.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/parse_options.h"
#include "sim/cli/run_status.h"
#include "sim/loader/elf.h"
#include "sim/session/run_report.h"
#include "sim/trace/atomic_file.h"
#include "sim/tracing/insn_trace.h"

namespace po = boost::program_options;

namespace gap8::cli {

using namespace gap8::session;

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
    "130 interrupted by SIGINT or SIGTERM (the run stops, the summary is printed, output files are whole).\n";

/// The signature's word range (Spike's +signature=), checked before the run so that a program without
/// the symbols fails at once.
struct SignatureRange {
    uint32_t begin = 0, end = 0;
};

SignatureRange signature_range(const loader::ElfImage& image) {
    auto begin = image.symbol("begin_signature"), end = image.symbol("end_signature");
    if (!begin || !end)
        throw std::runtime_error(image.path + ": no begin_signature/end_signature symbols for --signature");
    if (*end < *begin)
        throw std::runtime_error(fmt::format("{}: end_signature 0x{:08x} is below begin_signature 0x{:08x}",
                                             image.path, *end, *begin));
    return {*begin, *end};
}

/// Writes the words between begin_signature and end_signature, one per line, into `out`.
void write_signature(trace::AtomicFile& out, SignatureRange range, const loader::ElfImage& image, Bus& bus) {
    std::string text;
    for (uint32_t a = range.begin; a < range.end; a += 4) {
        uint32_t w = 0;
        if (!bus.peek(a, 4, w))
            throw std::runtime_error(
                fmt::format("{}: signature word at 0x{:08x} is not in RAM", image.path, a));
        text += fmt::format("{:08x}\n", w);
    }
    out.write(text);
    out.commit();
}

} // namespace

int exec_command(int argc, char** argv) {
    std::string program, trace, signature;
    std::vector<std::string> regions;
    uint64_t max_cycles = 0;
    bool json = false;
    ConfigOptions config_options;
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
    if (!regions.empty()) {
        try {
            std::vector<CodeRegionSpec> specs;
            for (const std::string& text : regions)
                for (CodeRegionSpec& s : parse_code_region_specs(text))
                    specs.push_back(std::move(s));
            soc.set_code_regions(std::make_shared<CodeRegions>(code_regions_from_elf(image, specs)));
        } catch (const CodeRegionError& e) {
            throw po::error(std::string("--regions: ") + e.what());
        }
    }

    // Every output is opened (as FILE.partial) before the run: an unwritable path fails now, not after a
    // long run, and a run that ends early leaves each file whole or absent.
    std::optional<SignatureRange> sig_range;
    std::optional<trace::AtomicFile> sig_file, trace_out;
    if (!signature.empty()) {
        sig_range = signature_range(image);
        sig_file.emplace(signature);
    }
    std::vector<std::unique_ptr<InsnTrace>> tracers; // the FC's, then one per cluster core
    if (!trace.empty()) {
        std::string kind = trace.substr(0, trace.find(':'));
        if (kind != "insn") throw po::error("--trace: unknown trace kind '" + kind + "' (known: insn)");
        std::FILE* trace_file = stderr;
        if (trace.size() > 5) trace_file = trace_out.emplace(trace.substr(5)).get();
        InsnTrace::write_header(trace_file);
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
    RunResult result;
    {
        InterruptibleRun interruptible(soc.scheduler(), soc.fc().hart().clock);
        result = soc.run(max_cycles ? max_cycles : UINT64_MAX, progress, 1ull << 24);
    }
    if (shown) fmt::print(stderr, "\n");
    const bool interrupted = result.end == RunResult::End::Interrupted;

    // The outputs: a failure to write one is reported, and changes the status only of a run that
    // otherwise succeeded; the run's own message and status come first.
    std::vector<std::string> output_errors;
    auto finish = [&](const char* what, const std::function<void()>& write) {
        try {
            write();
        } catch (const std::exception& e) {
            output_errors.push_back(fmt::format("cannot write {}: {}", what, e.what()));
        }
    };
    if (trace_out) finish("the instruction trace", [&] { trace_out->commit(); });
    if (sig_file && !interrupted)
        finish("the signature", [&] { write_signature(*sig_file, *sig_range, image, soc.fc_bus()); });

    const int status = exit_status(result);
    nlohmann::ordered_json report = with_build_info(run_report(soc, result, image));
    report["status"] = status;
    if (interrupted) report["signal"] = strsignal(InterruptibleRun::signal_caught());
    if (json) {
        std::cout << report.dump(2) << "\n";
    } else {
        std::cout.flush();
        if (result.fault)
            std::cerr << "gap8sim: " << fault_message(*result.fault, image, result.fault_core) << "\n";
        if (result.end == RunResult::End::Deadlock)
            std::cerr << "gap8sim: deadlock: every core sleeps on its event unit and no event is pending\n";
        const uint32_t pc = soc.fc().hart().pc;
        const std::string at = fmt::format("pc 0x{:08x}{}", pc,
                                           image.describe(pc).empty() ? "" : " (" + image.describe(pc) + ")");
        if (result.end == RunResult::End::Limit)
            std::cerr << fmt::format("gap8sim: stopped after {} FC cycles (--max-cycles) at {}\n",
                                     result.fc_cycles, at);
        if (interrupted)
            std::cerr << fmt::format("gap8sim: interrupted ({}) after {} FC cycles, FC at {}\n",
                                     strsignal(InterruptibleRun::signal_caught()), result.fc_cycles, at);
        std::cerr << run_report_text(report);
    }
    for (const std::string& e : output_errors)
        std::cerr << "gap8sim: " << e << "\n";
    return output_errors.empty() || status != 0 ? status : kExitUsage;
}

} // namespace gap8::cli
