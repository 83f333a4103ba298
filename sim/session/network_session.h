#pragma once
// `run`: a network on the simulated GAP8 as a caller asks for it. The request (the run file's and the
// command line's choices, the resolved platform and power model, the trace) becomes a run::RunSpec with
// the defaults of `gap8sim run --help`, checked, and with its input and parameters read once; the run
// itself is run::run_network; its report and its trace set are written from the result.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "kernels/run/network_run.h"
#include "platform/gap8/params.h"
#include "sim/power/power_config.h"
#include "sim/session/network_report.h"
#include "sim/session/run_config.h"
#include "sim/trace/staged_files.h"

namespace gap8::session {

struct NetworkRequest {
    RunChoices choices;  ///< the run file's, with the command line's merged over them
    Gap8Params platform; ///< the resolved configuration (choices.platform applied already)
    power::PowerParams power = power::default_power_params();
    uint64_t max_fc_cycles = 0;           ///< 0: no limit
    int64_t l2_budget_bytes = 0;          ///< 0: all the L2 after the runner's code and data
    std::optional<std::string> trace_dir; ///< set: the power trace set is written there
    uint32_t sample_rate_Hz = 0;          ///< the power trace's rate (with trace_dir)
};

/// The run `request` describes, ready for run::run_network: the defaults filled in (RunSpec's own, the
/// family's resblock 1.0 with by-pass), a --model and its input and expected outputs read, the checks before
/// the run done (run_checks.h), the family's input image and weights read once (so that a pipe or a FIFO
/// can be the input). Throws RequestError for choices that cannot go together, std::runtime_error or
/// config::ConfigError for a file that does not read: before anything is built.
run::RunSpec prepare_network_run(const NetworkRequest& request);

/// The report of the run as one JSON document (network_report_json), whose "trace" gains the rate, the
/// samples and the files when the trace set is written.
nlohmann::ordered_json network_run_json(const run::NetworkRunResult& result, const run::RunSpec& spec,
                                        const ReportOptions& options,
                                        const std::optional<std::string>& trace_dir);

/// Whether a trace set is written: only of a network that ended (the finished frames of a run cut short
/// are in the report, not traced).
bool has_trace(const run::NetworkRunResult& result);

/// What the report says of the run besides its result: the check, the parameters' origin, the exit
/// status, and the trace (written only of a network that ended, has_trace()).
ReportOptions report_options(const run::RunSpec& spec, const run::NetworkRunResult& result, int status,
                             const std::optional<std::string>& trace_dir);

/// The run's trace set for `dir` (sim/tracing/run_traces.h: power.rld, power.csv, power_tidy.csv,
/// power.svg, and `report_json` as report.json), titled with what ran, each file whole under a staged
/// name: publish() puts the five in place at once.
trace::StagedFiles stage_network_traces(const std::string& dir, const run::NetworkRunResult& result,
                                        const nlohmann::ordered_json& report_json);

/// The run's supplies and clocks, GAP8's 8 cores and the configured banks: where the power keys are added
/// up (power::power_sum_warnings).
power::PowerSumPoint power_sum_point(const Gap8Params& p);

/// "resblock γ0.125 no by-pass", or a model's id: what ran, for the trace's title and comment.
std::string network_label(const net::Network& n);

} // namespace gap8::session
