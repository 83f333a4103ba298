// gap8sim regress record|check: the per-layer cycle regression of any run files (sim/regress/README.md).
#include <fnmatch.h>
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
#include "sim/config/closest_name.h"
#include "sim/regress/baseline.h"
#include "sim/regress/compare.h"
#include "sim/regress/file_digest.h"
#include "sim/regress/junit.h"
#include "sim/regress/run_files.h"
#include "sim/regress/tolerance.h"
#include "sim/session/run_config.h"
#include "sim/trace/atomic_file.h"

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

constexpr const char* kCheckUsage =
    "Usage: gap8sim regress check BASELINE.json [--run NAME]... [--tolerance METRIC=PCT]... [--junit FILE]\n"
    "                             [-p PATH=VALUE]... [--opp NAME|FILE] [--config FILE] [--fc-mhz F] ...\n"
    "Runs the baseline's runs again on this build: each run file (its path relative to BASELINE.json's\n"
    "folder; refused if it or a file it names changed since the record, SHA-256), with the platform and\n"
    "power options given here over the file's (as 'gap8sim run RUN.yaml -p ...' applies them). Prints a\n"
    "line per run (PASS or FAIL, layers and values compared) and, for each value that moved beyond its\n"
    "tolerance, 'RUN LAYER: METRIC BASELINE -> NOW (CHANGE, %; tolerance T %)'; a layer in only one of the\n"
    "two is a failure too. Tolerances are percentages of the baseline value, per metric: cluster_cycles,\n"
    "fc_cycles, dma_bytes, l3_bytes exact (0), energy_uJ 0.1 (the power model's energy: it also moves with\n"
    "configs/power/gap8.yaml, the supplies and -p power.KEY). Only the metrics the baseline holds are\n"
    "compared. --junit FILE writes JUnit XML: a testsuite per run, a testcase per layer.\n"
    "Exit status: 0 nothing moved beyond the tolerance; 1 something did, or a run failed; 2 bad input or a\n"
    "check that would pass vacuously (see 'gap8sim regress --help'); 130 interrupted.\n";

/// "1 layer", "2 layers".
std::string count_of(std::size_t n, const char* noun) {
    return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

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

/// "[2/5] dory-residual" on stderr before a run, and what it measured after.
void progress_line(std::size_t i, std::size_t n, const std::string& name, const MeasuredRun& m) {
    std::cerr << fmt::format("regress: [{}/{}] {}: {}, {:.1f} s{}\n", i + 1, n, name,
                             count_of(m.layers.size(), "layer"), m.seconds,
                             m.error.empty() ? "" : " (the run failed)");
}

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

/// The baseline's runs that the --run patterns select (all without one); a pattern that selects none is
/// an error naming the nearest run.
std::vector<const regress::RunRecord*>
select_runs(const regress::Baseline& b, const std::vector<std::string>& patterns, const std::string& path) {
    std::vector<const regress::RunRecord*> out;
    std::vector<std::string> names;
    for (const regress::RunRecord& r : b.runs)
        names.push_back(r.name);
    for (const std::string& p : patterns) {
        bool any = false;
        for (const regress::RunRecord& r : b.runs)
            any = any || fnmatch(p.c_str(), r.name.c_str(), 0) == 0;
        if (!any) {
            const std::string near = config::closest_name(p, names);
            throw po::error(fmt::format("--run {}: no run of {} is called so ({}{} runs: {}{})", p, path,
                                        near.empty() ? "" : "did you mean " + near + "? ", b.runs.size(),
                                        names.front(), names.size() > 1 ? ", ..." : ""));
        }
    }
    for (const regress::RunRecord& r : b.runs) {
        bool chosen = patterns.empty();
        for (const std::string& p : patterns)
            chosen = chosen || fnmatch(p.c_str(), r.name.c_str(), 0) == 0;
        if (chosen) out.push_back(&r);
    }
    return out;
}

/// "-p cluster.tcdm.banks=8 --fc-mhz 100": what the check changed, for its header.
std::string overrides_text(const ConfigOptions& o) {
    std::string out;
    auto add = [&](const std::string& s) { out += (out.empty() ? "" : " ") + s; };
    if (o.opp) add("--opp " + *o.opp);
    if (o.config_file) add("--config " + *o.config_file);
    for (const std::string& p : o.overrides)
        add("-p " + p);
    if (o.fc_mhz) add(fmt::format("--fc-mhz {}", o.fc_mhz));
    if (o.cl_mhz) add(fmt::format("--cl-mhz {}", o.cl_mhz));
    if (o.vdd_v) add(fmt::format("--vdd {}", o.vdd_v));
    if (o.fc_vdd_v) add(fmt::format("--fc-vdd {}", o.fc_vdd_v));
    if (o.cl_vdd_v) add(fmt::format("--cl-vdd {}", o.cl_vdd_v));
    return out;
}

int regress_check(int argc, char** argv) {
    std::vector<std::string> tolerance_texts, patterns;
    std::string junit;
    ConfigOptions overrides;
    overrides.power_keys = true;
    overrides.offer_print_config = false;
    po::options_description desc("Options");
    desc.add_options() //
        ("run", po::value(&patterns)->composing()->value_name("NAME"),
         "check only the runs of this name, or matching this shell pattern ('PenguiNet_32*'); repeatable") //
        ("tolerance", po::value(&tolerance_texts)->composing()->value_name("METRIC=PCT"),
         "how far METRIC may move, % of the baseline value (cluster_cycles=2, energy_uJ=0.5%); repeatable; "
         "default 0 for cycles and bytes, 0.1 for energy_uJ") //
        ("junit", po::value(&junit)->value_name("FILE"),
         "also write the outcome as JUnit XML (a testsuite per run, a testcase per layer)");
    overrides.add_to(desc);
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {"baseline"}, vm, kCheckUsage)) return 0;
    require_positional(vm, {"baseline"}, kCheckUsage);
    if (vm.count("junit") && junit.empty()) throw po::error("--junit: an empty path");
    const std::string path = vm["baseline"].as<std::string>();

    regress::Tolerances tolerances;
    const regress::Baseline baseline = regress::read_baseline(path);
    for (const std::string& t : tolerance_texts) {
        try {
            tolerances.set(t);
        } catch (const std::invalid_argument& e) {
            throw po::error(e.what());
        }
        const std::size_t m = regress::metric_index(t.substr(0, t.find('=')), "--tolerance");
        if (std::find(baseline.metrics.begin(), baseline.metrics.end(), m) == baseline.metrics.end())
            throw po::error(
                fmt::format("--tolerance {}: {} does not hold {} (it was recorded with --metrics)", t, path,
                            regress::kMetrics[m].name));
    }
    const std::vector<const regress::RunRecord*> runs = select_runs(baseline, patterns, path);

    // Every run file and input checked against the record before anything runs.
    std::vector<session::RunChoices> choices;
    for (const regress::RunRecord* r : runs) {
        const std::string file = regress::path_to_baseline_entry(r->run_file, path);
        std::string sha;
        try {
            sha = regress::file_sha256(file);
        } catch (const std::runtime_error&) {
            throw std::runtime_error(fmt::format("{}: run {}: its run file {} cannot be read ({} relative to "
                                                 "the baseline's folder)",
                                                 path, r->name, file, r->run_file));
        }
        choices.push_back(session::read_run_file(file));
        const std::string why =
            regress::changed_since_record(*r, sha, regress::run_inputs(choices.back(), path));
        if (!why.empty())
            throw std::runtime_error(fmt::format("{}: run {}: {}; a meant change is recorded again with "
                                                 "gap8sim regress record",
                                                 path, r->name, why));
    }

    std::optional<trace::AtomicFile> junit_file; // an unwritable FILE fails now, before the runs
    if (!junit.empty()) junit_file.emplace(junit);
    const std::string changed = overrides_text(overrides);
    std::cout << fmt::format("gap8sim regress check {}: {} of {} runs; baseline by gap8sim {} (commit {}), "
                             "this build gap8sim {} (commit {}){}\n",
                             path, runs.size(), baseline.runs.size(), baseline.gap8sim_version,
                             baseline.gap8sim_commit, build_version(), build_commit(),
                             changed.empty() ? "" : "; with " + changed);
    std::vector<regress::RunComparison> results;
    std::size_t width = 0;
    for (const regress::RunRecord* r : runs)
        width = std::max(width, r->name.size());
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const regress::RunRecord& r = *runs[i];
        const MeasuredRun m = measure_run(choices[i], overrides, r.name);
        if (m.interrupted) return kExitInterrupted;
        progress_line(i, runs.size(), r.name, m);
        regress::RunComparison c;
        if (m.error.empty())
            c = regress::compare_run(r, m.layers, baseline.metrics, tolerances);
        else
            c = {r.name, m.error, {}, 0, 0};
        c.seconds = m.seconds;
        std::size_t within = 0;
        for (const regress::LayerComparison& l : c.layers)
            for (const regress::ValueMove& v : l.moves)
                within += !v.beyond;
        const std::string moved_within =
            within ? fmt::format(" ({} moved within the tolerance)", count_of(within, "value")) : "";
        if (!c.error.empty())
            std::cout << fmt::format("FAIL  {:<{}}  the run failed: {}\n", r.name, width, c.error);
        else
            std::cout << fmt::format(
                "{}  {:<{}}  {}, {}{}{}\n", c.failed() ? "FAIL" : "PASS", r.name, width,
                count_of(c.layers.size(), "layer"), count_of(c.values_compared, "value"),
                c.failed() ? fmt::format(": {} beyond the tolerance", count_of(c.failed_layers(), "layer"))
                           : "",
                moved_within);
        if (c.failed() && c.error.empty()) std::cout << regress::failure_text(c, tolerances);
        std::cout.flush();
        results.push_back(std::move(c));
    }
    defer_interrupts_to_exit();
    if (junit_file) {
        junit_file->write(regress::junit_xml(results, tolerances, "gap8sim regress check " + path));
        junit_file->commit();
    }
    std::size_t layers = 0, failed_layers = 0, values = 0, errors = 0;
    std::vector<std::string> failed_runs;
    for (const regress::RunComparison& c : results) {
        layers += c.layers.size();
        failed_layers += c.failed_layers();
        values += c.values_compared;
        errors += !c.error.empty();
        if (c.failed()) failed_runs.push_back(c.run);
    }
    if (!failed_runs.empty()) {
        std::string names;
        for (const std::string& n : failed_runs)
            names += (names.empty() ? "" : ", ") + n;
        std::cout << fmt::format(
            "FAIL: {} of {} ({}): {}{} of {} beyond the tolerance or in one side only; {} compared\n",
            failed_runs.size(), count_of(results.size(), "run"), names,
            errors ? fmt::format("{} failed to run, ", count_of(errors, "run")) : "", failed_layers,
            count_of(layers, "layer"), count_of(values, "value"));
        return 1;
    }
    if (values == 0) {
        std::cerr << fmt::format("gap8sim regress check: {}: compared nothing (no layer of the runs checked "
                                 "holds a value): a check that compares nothing does not pass\n",
                                 path);
        return kExitUsage;
    }
    std::cout << fmt::format("PASS: {}, {}, {} compared, none moved beyond the tolerance\n",
                             count_of(results.size(), "run"), count_of(layers, "layer"),
                             count_of(values, "value"));
    return 0;
}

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
