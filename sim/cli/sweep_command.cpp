// gap8sim sweep: a design-space sweep, its shards merged, its Pareto plot (sim/sweep/README.md).
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sched.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/diagnostics.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/parse_options.h"
#include "sim/config/config.h"
#include "sim/sweep/merge.h"
#include "sim/sweep/point_config.h"
#include "sim/sweep/points.h"
#include "sim/sweep/progress.h"
#include "sim/sweep/results.h"
#include "sim/sweep/runner.h"
#include "sim/sweep/shard.h"
#include "sim/sweep/sweep_file.h"
#include "sim/sweep/sweep_plot.h"
#include "sim/trace/atomic_file.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

constexpr const char* kUsage =
    "Usage: gap8sim sweep SWEEP.yaml -o DIR [-j N] [--shard I/N] [--list]\n"
    "       gap8sim sweep merge DIR... -o DIR\n"
    "       gap8sim sweep plot DIR -o FILE.svg\n"
    "Runs every point of a sweep: SWEEP.yaml holds the keys of a run file (configs/runs/README.md), each a\n"
    "fixed value or an axis under axes: (the points are the cartesian product, the last axis the fastest)\n"
    "or a points: list of maps. Short forms: network: NAME (network.block), gamma, bypass, block "
    "(network.*),\n"
    "fc_mhz, cl_mhz, vdd_v, fc_vdd_v, cl_vdd_v (clocks.*); platform.KEY and power.KEY name -p's keys.\n"
    "Each point is `gap8sim run DIR/points/NNNN.yaml --json` in a process of its own, N at once (-j,\n"
    "default: the CPUs this process may use), plus the point's L2/L1 plan. One row per point goes to\n"
    "DIR/results.csv and DIR/results.jsonl as it finishes (whole lines; sorted by point at the end): its\n"
    "parameters, cluster and FC cycles, latency, fps, power per domain, energy per inference, L2 peaks, the\n"
    "check, the gap8sim version and commit and the point's configuration hash (columns: "
    "sim/sweep/README.md).\n"
    "A failed point is recorded with its error and the rest go on. Ctrl-C stops the running points and "
    "leaves\n"
    "the rows written so far whole; the same sweep into the same DIR again runs only the points without an\n"
    "ok row (by configuration hash). DIR/sweep.json names the sweep, its shard and the gap8sim commit: a "
    "DIR\n"
    "of another sweep, shard or commit is refused.\n"
    "--shard I/N runs the points k with k mod N = I - 1 (1 <= I <= N): N disjoint slices that cover the\n"
    "sweep, the same on every machine; `sweep merge` joins their folders and refuses to mix sweeps or "
    "commits.\n"
    "`sweep plot` draws the Pareto fronts of fps against energy per inference and of latency against the L2\n"
    "peak; colour: gamma, shape: operating point, each point numbered.\n"
    "Exit status: 0 every point ran, 1 some point failed (its row says why), 2 bad input, 130 interrupted.\n";

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int) { g_stop = 1; }

/// SIGINT and SIGTERM ask the sweep to stop (not SA_RESTART: the wait for the points wakes up).
void install_stop_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

int cpus_available() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(CPU_COUNT(&set), 1);
    return std::max(static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)), 1);
}

std::string self_executable() {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw std::runtime_error("cannot find the gap8sim executable (/proc/self/exe): " + ec.message());
    return p.string();
}

/// `gap8sim sweep merge DIR... -o DIR`: its positionals are any number of folders.
int merge_command(int argc, char** argv) {
    std::vector<std::string> dirs;
    std::string out;
    po::options_description desc("Options"), hidden, all;
    desc.add_options()("output,o", po::value(&out)->value_name("DIR"), "the merged results' folder") //
        ("help,h", "show this help")                                                                 //
        ("quiet,q", "print no warnings (errors are still printed)");
    hidden.add_options()("dirs", po::value(&dirs));
    all.add(desc).add(hidden);
    po::positional_options_description pos;
    pos.add("dirs", -1);
    po::variables_map vm;
    const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    try {
        po::store(po::command_line_parser(argc, argv).options(all).positional(pos).style(style).run(), vm);
        po::notify(vm);
    } catch (const po::error& e) {
        throw po::error(std::string(e.what()) + "\n" + kUsage);
    }
    if (vm.count("help")) {
        std::cout << kUsage << "\n" << desc;
        return 0;
    }
    set_quiet(vm.count("quiet") > 0);
    if (dirs.empty()) throw po::error(std::string("merge: no folder to merge\n") + kUsage);
    if (out.empty()) throw po::error(std::string("merge: -o DIR is required\n") + kUsage);
    const sweep::MergeSummary m = sweep::merge_sweeps(dirs, out);
    std::cerr << fmt::format("sweep merge: {} rows of {} points from {} folders into {}/results.csv{}\n",
                             m.rows, m.points, dirs.size(), out,
                             m.failed ? fmt::format(" ({} failed)", m.failed) : "");
    if (!m.missing.empty()) {
        std::vector<int> shown(m.missing.begin(), m.missing.begin() + std::min<size_t>(m.missing.size(), 20));
        warn(fmt::format("{} of {} points have no row (a shard not run or not finished?): {}{}",
                         m.missing.size(), m.points, fmt::join(shown, ", "),
                         m.missing.size() > shown.size() ? ", ..." : ""));
    }
    return m.failed ? kExitProgramFailed : 0;
}

int plot_command(int argc, char** argv) {
    std::string out;
    po::options_description desc("Options");
    desc.add_options()("output,o", po::value(&out)->value_name("FILE.svg"), "the figure (SVG)");
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {"dir"}, vm, kUsage)) return 0;
    require_positional(vm, {"dir"}, kUsage);
    if (out.empty()) throw po::error(std::string("plot: -o FILE.svg is required\n") + kUsage);
    const std::string dir = vm["dir"].as<std::string>();
    const std::optional<nlohmann::json> manifest = sweep::read_manifest(dir);
    if (!manifest)
        throw config::ConfigError(fmt::format("{}: no sweep.json: not a gap8sim sweep's folder", dir));
    trace::AtomicFile file(out); // an unwritable FILE fails before anything is read
    const std::vector<sweep::Row> rows = sweep::read_rows(dir + "/results.jsonl");
    const std::vector<sweep::PlotPoint> points = sweep::plot_points(rows);
    const std::string title =
        fmt::format("{}: {} of {} points ran (gap8sim {})", manifest->value("sweep_file", dir), points.size(),
                    manifest->value("points", 0), (*manifest)["gap8sim"].value("commit", "?"));
    file.write(sweep::sweep_plot_svg(points, title));
    file.commit();
    if (points.size() < rows.size())
        warn(fmt::format("{} of {} rows not plotted (failed, or without fps, energy or an L2 peak)",
                         rows.size() - points.size(), rows.size()));
    return 0;
}

int run_sweep_command(int argc, char** argv) {
    std::string out, shard_text;
    int jobs = 0;
    bool list = false;
    po::options_description desc("Options");
    desc.add_options()("output,o", po::value(&out)->value_name("DIR"),
                       "the results' folder (created if need be)") //
        ("jobs,j", integer_option<int>(&jobs, "jobs", 1, 4096)->value_name("N"),
         fmt::format("points run at once (default: the CPUs this process may use, here {})", cpus_available())
             .c_str()) //
        ("shard", po::value(&shard_text)->value_name("I/N"),
         "run only the I-th of N disjoint slices of the points (1 <= I <= N; point k is in slice k mod N + "
         "1)") //
        ("list", po::bool_switch(&list),
         "print the points (number, configuration hash, parameters) and exit");
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {"sweep_file"}, vm, kUsage)) return 0;
    require_positional(vm, {"sweep_file"}, kUsage);
    sweep::Shard shard;
    if (vm.count("shard")) try {
            shard = sweep::parse_shard(shard_text);
        } catch (const std::invalid_argument& e) {
            throw po::error(std::string("--shard ") + e.what());
        }
    const sweep::SweepFile s = sweep::read_sweep_file(vm["sweep_file"].as<std::string>());
    if (list) {
        for (const sweep::Point& p : sweep::expand(s))
            if (shard.contains(p.index))
                std::cout << fmt::format("{}\t{}\t{}\n", p.index, sweep::resolve_point(p, s.path).hash,
                                         sweep::params_text(p));
        return 0;
    }
    if (out.empty()) throw po::error(std::string("-o DIR is required\n") + kUsage);
    install_stop_handlers();
    sweep::RunnerOptions o{.executable = self_executable(),
                           .out_dir = out,
                           .jobs = jobs ? jobs : cpus_available(),
                           .shard = shard,
                           .sharded = vm.count("shard") > 0,
                           .version = std::string(build_version()),
                           .commit = std::string(build_commit()),
                           .stop = &g_stop,
                           .progress = quiet() ? nullptr : stderr,
                           .progress_bar = isatty(STDERR_FILENO) != 0};
    const sweep::RunnerSummary r = sweep::run_sweep(s, o);
    std::cerr << fmt::format("sweep: {} of {} points in this run{}: {} run, {} already done, {} failed; {} "
                             "(children's CPU {}); {}/results.csv\n",
                             r.selected, r.points, o.sharded ? " (shard " + shard.text() + ")" : "", r.ran,
                             r.skipped, r.failed, sweep::duration_text(r.wall_s),
                             sweep::duration_text(r.child_cpu_s), out);
    if (r.interrupted) {
        std::cerr << "sweep: interrupted: the rows written are whole; run the same command again to finish\n";
        return kExitInterrupted;
    }
    return r.failed ? kExitProgramFailed : 0;
}

} // namespace

int sweep_command(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "merge") return merge_command(argc - 1, argv + 1);
    if (argc >= 2 && std::string(argv[1]) == "plot") return plot_command(argc - 1, argv + 1);
    return run_sweep_command(argc, argv);
}

} // namespace gap8::cli
