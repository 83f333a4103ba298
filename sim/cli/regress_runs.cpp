#include "sim/cli/regress_runs.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <unistd.h>

#include <fmt/format.h>

#include "platform/gap8/load_params.h"
#include "sim/cli/interrupt.h"
#include "sim/cli/power_options.h"
#include "sim/cli/progress_line.h"
#include "sim/power/power_config.h"
#include "sim/session/network_report.h"
#include "sim/session/network_session.h"
#include "sim/session/run_end.h"

namespace gap8::cli {

namespace {

std::string run_error(const run::NetworkRunResult& r, const run::RunSpec& spec) {
    if (r.sim.end != RunResult::End::Exited)
        return fmt::format("the run ended early ({}) after {} of {} frames", session::end_name(r.sim.end),
                           r.frames.size(), r.frames_requested);
    if (r.sim.exit_code != 0) return fmt::format("the runner exited with code {}", r.sim.exit_code);
    if (!r.network_ended) return "the run ended before the network did";
    if (r.mismatch) return session::check_line(r, spec.check, spec.expected_dir);
    return "";
}

} // namespace

MeasuredRun measure_run(const session::RunChoices& choices, const ConfigOptions& overrides,
                        const std::string& label) {
    session::NetworkRequest request;
    request.choices = choices;
    config::Config cfg = overrides.preset_base(choices.opp);
    session::apply_platform(cfg, choices.platform);
    cfg = overrides.resolve(std::move(cfg));
    const PowerOptions power; // the built-in model, the file's power keys, then -p power.KEY
    request.platform = load_params(cfg);
    request.power = power::load_power_params(power.resolve(overrides.overrides, choices.power));
    const run::RunSpec spec = session::prepare_network_run(request);

    const auto started = std::chrono::steady_clock::now();
    ProgressLine line;
    auto progress = [&](uint64_t fc_cycles) {
        line.update([&](double s) {
            return fmt::format("{}: {:.1f} M FC cycles, {:.0f} s ", label, fc_cycles / 1e6, s);
        });
    };
    auto interruptible = [](Gap8Soc& soc) -> std::shared_ptr<void> {
        return std::make_shared<InterruptibleRun>(soc.scheduler(), soc.fc().hart().clock);
    };
    const run::NetworkRunResult result = run::run_network(spec, progress, interruptible);
    line.erase();

    MeasuredRun m;
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    m.network = result.net.id;
    m.interrupted = result.sim.end == RunResult::End::Interrupted;
    m.error = run_error(result, spec);
    for (std::size_t f = 0; f < result.frames.size(); ++f)
        for (const run::LayerStats& l : result.frames[f].layers)
            m.layers.push_back({static_cast<int>(f) + 1, fmt::format("{:02}_{}", l.index, l.dory_name),
                                regress::layer_values(l)});
    if (m.error.empty() && m.layers.empty()) m.error = "the run measured no layers";
    return m;
}

std::string count_of(std::size_t n, const char* noun) {
    return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

void progress_line(std::size_t i, std::size_t n, const std::string& name, const MeasuredRun& m) {
    std::cerr << fmt::format("regress: [{}/{}] {}: {}, {:.1f} s{}\n", i + 1, n, name,
                             count_of(m.layers.size(), "layer"), m.seconds,
                             m.error.empty() ? "" : " (the run failed)");
}

} // namespace gap8::cli
