// gap8sim regress record: run the run files and write the baseline (sim/regress/README.md).
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/config_options.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/interrupt.h"
#include "sim/cli/parse_options.h"
#include "sim/cli/regress_runs.h"
#include "sim/regress/baseline.h"
#include "sim/regress/file_digest.h"
#include "sim/regress/run_files.h"
#include "sim/session/run_config.h"
#include "sim/trace/atomic_file.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

constexpr const char* kRecordUsage =
    "Usage: gap8sim regress record RUN.yaml... -o BASELINE.json [--metrics LIST]\n"
    "Runs each run file (configs/runs/README.md: any network, family or model, any configuration) as\n"
    "'gap8sim run RUN.yaml' does, without its trace, and writes the baseline: per run (named after its "
    "file,\n"
    "without .yaml: the names must differ) the run file's path relative to BASELINE.json's folder, the\n"
    "SHA-256 of its content and of the model, input and opp files it names (not of the weights and\n"
    "expected folders), the network, and per layer of every frame the metrics. Nothing is written unless\n"
    "every run ends as it should. A progress line per run goes to stderr.\n"
    "Exit status: 0 written; 1 a run failed; 2 bad command line, run file or input; 130 interrupted.\n";

/// "cluster_cycles,fc_cycles" -> their indices in kMetrics' order.
std::vector<std::size_t> parse_metrics(const std::string& text) {
    std::set<std::size_t> chosen;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string name = text.substr(at, comma - at);
        try {
            if (name.empty()) throw std::invalid_argument("--metrics " + text + ": an empty metric name");
            chosen.insert(regress::metric_index(name, "--metrics " + text));
        } catch (const std::invalid_argument& e) {
            throw po::error(e.what());
        }
        at = comma + 1;
    }
    return {chosen.begin(), chosen.end()};
}

} // namespace

int regress_record(int argc, char** argv) {
    std::string output, metrics_text;
    po::options_description desc("Options");
    desc.add_options() //
        ("output,o", po::value(&output)->value_name("BASELINE.json"),
         "the baseline to write (replaced whole, or not at all)") //
        ("metrics", po::value(&metrics_text)->value_name("LIST"),
         fmt::format("the metrics to keep, comma-separated (default all: {})", regress::metric_names())
             .c_str());
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {"run_files..."}, vm, kRecordUsage)) return 0;
    if (!vm.count("run_files"))
        throw po::error(std::string("no run file: give the RUN.yaml files to record\n") + kRecordUsage);
    if (!vm.count("output"))
        throw po::error(std::string("-o BASELINE.json: where to write the baseline\n") + kRecordUsage);
    if (output.empty()) throw po::error("-o: an empty path");
    regress::Baseline baseline;
    baseline.gap8sim_version = build_version();
    baseline.gap8sim_commit = build_commit();
    if (vm.count("metrics"))
        baseline.metrics = parse_metrics(metrics_text);
    else
        for (std::size_t m = 0; m < regress::kMetricCount; ++m)
            baseline.metrics.push_back(m);

    // Every run file read (and its inputs hashed) before anything runs.
    const auto files = vm["run_files"].as<std::vector<std::string>>();
    std::vector<session::RunChoices> choices;
    for (const std::string& file : files) {
        if (file.empty()) throw po::error("an empty run file name");
        regress::RunRecord r;
        r.name = regress::run_name(file);
        for (std::size_t i = 0; i < baseline.runs.size(); ++i)
            if (baseline.runs[i].name == r.name)
                throw po::error(fmt::format("{} and {}: both runs would be named {} in the baseline (the run "
                                            "file's name without .yaml); rename one",
                                            files[i], file, r.name));
        r.sha256 = regress::file_sha256(file);
        choices.push_back(session::read_run_file(file));
        r.run_file = regress::path_from_baseline(file, output);
        r.inputs = regress::run_inputs(choices.back(), output);
        baseline.runs.push_back(std::move(r));
    }
    trace::AtomicFile out(output); // an unwritable BASELINE fails now, before the runs

    ConfigOptions none; // the run files as they are
    none.power_keys = true;
    for (std::size_t i = 0; i < files.size(); ++i) {
        regress::RunRecord& r = baseline.runs[i];
        const MeasuredRun m = measure_run(choices[i], none, r.name);
        if (m.interrupted) return kExitInterrupted;
        progress_line(i, files.size(), r.name, m);
        if (!m.error.empty()) {
            std::cerr << fmt::format("gap8sim regress record: {}: {}; nothing written\n", files[i], m.error);
            return 1;
        }
        r.network = m.network;
        for (regress::LayerRecord l : m.layers) {
            regress::MetricValues kept;
            for (const std::size_t metric : baseline.metrics)
                kept[metric] = l.values[metric];
            l.values = kept;
            r.layers.push_back(std::move(l));
        }
    }
    defer_interrupts_to_exit();
    out.write(regress::baseline_json(baseline).dump(2) + "\n");
    out.commit();
    std::size_t layers = 0;
    for (const regress::RunRecord& r : baseline.runs)
        layers += r.layers.size();
    std::cout << fmt::format("wrote {}: {}, {}, {} (gap8sim {}, commit {})\n", output,
                             count_of(baseline.runs.size(), "run"), count_of(layers, "layer"),
                             count_of(baseline.metrics.size(), "metric"), baseline.gap8sim_version,
                             baseline.gap8sim_commit);
    return 0;
}

} // namespace gap8::cli
