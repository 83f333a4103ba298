#include "sim/session/exec_session.h"

#include <cstdio>
#include <exception>

#include <fmt/format.h>

#include "kernels/run/power_run.h"
#include "platform/gap8/elf_code_regions.h"
#include "sim/loader/elf.h"
#include "sim/power/power_config.h"
#include "sim/session/run_report.h"
#include "sim/session/signature.h"
#include "sim/trace/atomic_file.h"
#include "sim/tracing/insn_trace.h"

namespace gap8::session {

namespace {

/// How often the progress callback runs, in FC cycles.
constexpr uint64_t kProgressFcCycles = 1ull << 24;

/// One instruction trace per core, the FC's first, all into `out`.
std::vector<std::unique_ptr<InsnTrace>> attach_insn_traces(Gap8Soc& soc, std::FILE* out,
                                                           const loader::ElfImage& image) {
    std::vector<std::unique_ptr<InsnTrace>> tracers;
    InsnTrace::write_header(out);
    tracers.push_back(std::make_unique<InsnTrace>(out, "fc", &image, soc.fc_domain()));
    soc.fc().set_tracer(tracers.back().get());
    Cluster& cl = soc.cluster();
    for (uint32_t i = 0; i < cl.cores(); ++i) {
        tracers.push_back(std::make_unique<InsnTrace>(out, cl.core(i).name().c_str(), &image, cl.domain()));
        cl.core(i).set_tracer(tracers.back().get());
    }
    return tracers;
}

uint64_t instructions(Gap8Soc& soc) {
    uint64_t n = soc.fc().hart().stats.instructions();
    for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
        n += soc.cluster().core(i).hart().stats.instructions();
    return n;
}

} // namespace

ExecResult exec_program(const ExecRequest& request, const ExecProgressFn& progress,
                        const ExecBeforeRun& before_run) {
    loader::ElfImage image = loader::read_elf(request.program);
    Gap8Soc soc(request.platform, request.program_output);
    soc.load(image);
    if (!request.regions.empty())
        soc.set_code_regions(std::make_shared<CodeRegions>(code_regions_from_elf(image, request.regions)));

    // Every output is opened before the run (the header's promise).
    std::optional<SignatureRange> sig_range;
    std::optional<trace::AtomicFile> sig_file, trace_out;
    if (!request.signature.empty()) {
        sig_range = signature_range(image);
        sig_file.emplace(request.signature);
    }
    std::vector<std::unique_ptr<InsnTrace>> tracers;
    if (request.insn_trace) {
        std::FILE* out = request.insn_trace->empty() ? stderr : trace_out.emplace(*request.insn_trace).get();
        tracers = attach_insn_traces(soc, out, image);
    }
    std::unique_ptr<RunObservers> observers;
    if (request.observers.any()) {
        observers = std::make_unique<RunObservers>(request.observers);
        observers->own_power = std::make_unique<power::PowerModel>(power::default_power_params(),
                                                                   run::power_point(soc), soc.activity());
        std::vector<InsnTracer*> traces;
        for (const auto& t : tracers)
            traces.push_back(t.get());
        observers->attach(soc, image, observers->own_power.get(), traces);
    }

    ExecResult result;
    {
        const std::shared_ptr<void> kept = before_run ? before_run(soc) : nullptr;
        Gap8Soc::Progress report_progress;
        if (progress)
            report_progress = [&](uint64_t fc_cycles) {
                progress({fc_cycles, instructions(soc), soc.fc_sleeping()});
            };
        result.run = soc.run(request.max_fc_cycles ? request.max_fc_cycles : UINT64_MAX, report_progress,
                             kProgressFcCycles);
    }

    // A failure to write an output is reported, and leaves the run's own result as it is.
    auto finish = [&](const char* what, auto write) {
        try {
            write();
        } catch (const std::exception& e) {
            result.output_errors.push_back(fmt::format("cannot write {}: {}", what, e.what()));
        }
    };
    if (trace_out) finish("the instruction trace", [&] { trace_out->commit(); });
    if (observers) {
        finish("the profile and the timelines", [&] { observers->finish(result.run.time_ps); });
        if (const profile::Profile* p = observers->profile())
            result.top_functions = profile::top_functions(*p, result.run.time_ps, 10);
        result.late_vcd_changes = observers->late_vcd_changes();
    }
    if (sig_file && result.run.end != RunResult::End::Interrupted)
        finish("the signature", [&] { write_signature(*sig_file, *sig_range, image, soc.fc_bus()); });

    result.report = run_report(soc, result.run, image);
    if (result.run.fault) result.fault_text = fault_message(*result.run.fault, image, result.run.fault_core);
    const uint32_t pc = soc.fc().hart().pc;
    const std::string symbol = image.describe(pc);
    result.fc_at = fmt::format("pc 0x{:08x}{}", pc, symbol.empty() ? "" : " (" + symbol + ")");
    return result;
}

} // namespace gap8::session
