// gap8sim regress check: the baseline's runs again on this build, the per-layer diff, JUnit
// (sim/regress/README.md).
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <fnmatch.h>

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

} // namespace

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

} // namespace gap8::cli
