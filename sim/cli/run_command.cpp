// gap8sim run: one or more inferences of a PULP-Dronet variant on the simulated GAP8, with what each layer
// cost.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include "kernels/run/markers.h"
#include "kernels/run/network_run.h"
#include "kernels/run/runner_program.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "platform/gap8/schema.h"
#include "sim/cli/build_info.h"
#include "sim/cli/commands.h"
#include "sim/cli/config_options.h"
#include "sim/cli/diagnostics.h"
#include "sim/cli/exit_codes.h"
#include "sim/cli/gdb_option.h"
#include "sim/cli/interrupt.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/observer_options.h"
#include "sim/cli/parse_options.h"
#include "sim/cli/power_options.h"
#include "sim/cli/progress_line.h"
#include "sim/cli/run_status.h"
#include "sim/config/schema_lookup.h"
#include "sim/power/power_config.h"
#include "sim/session/network_observers.h"
#include "sim/session/network_report.h"
#include "sim/session/network_session.h"
#include "sim/session/request_error.h"
#include "sim/session/run_checks.h"
#include "sim/session/run_config.h"
#include "sim/session/run_report.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

constexpr const char* kUsage =
    "Usage: gap8sim run [RUN.yaml] [--network resblock|depthwise] [--gamma G] [--bypass|--no-bypass]\n"
    "                   [--input FILE.pgm|synthetic] [--crop] [--weights DIR] [--seed N] [--cores N]\n"
    "       gap8sim run [RUN.yaml] --model FILE.onnx|FILE.yaml [--bn-bits 32|64] [--input FILE|synthetic]\n"
    "                   [--expected DIR] [--cores N] ...\n"
    "                   [--fc-mhz F] [--cl-mhz F] [--l1-budget-bytes N] [--l2-budget-bytes N]\n"
    "                   [--tiles planner|dory] [--deploy v3|dory-gap8]\n"
    "                   [--frames N] [--check outputs|layers] [--json] [--max-cycles N]\n"
    "                   [--opp NAME|FILE] [--vdd V] [--power FILE] [--trace-dir DIR] [--sample-rate SPS]\n"
    "                   [--config FILE] [-p PATH=VALUE] [--print-config]\n"
    "Runs inferences of a PULP-Dronet variant on the simulated GAP8 as the deployed application does:\n"
    "the FC boots, sets the network up and offloads each inference to the cluster, whose cores (8 unless\n"
    "--cores) run the DORY-style layers with the PULP-NN kernels while the next layer's weights stream\n"
    "from L3 (HyperRAM). The runner toggles a GPIO at every layer boundary; a layer's numbers are the\n"
    "activity between its two edges.\n"
    "--model runs any network DORY deploys instead: a NEMO-integerized ONNX graph, folded into DORY's\n"
    "layers as DORY's frontend does (kernels/onnx/README.md), or a network file "
    "(kernels/netfile/README.md),\n"
    "with the same runner, kernels, report, power and traces; --expected DIR compares every layer's output\n"
    "in L2 with DORY's DIR/out_layerN.txt (check expected).\n"
    "--deploy picks how the application around the layers runs them (kernels/target/runner/README.md):\n"
    "  v3         the PULP-Dronet v3 fork: the cluster started once, the team forked once per inference,\n"
    "             the next layer's weights read from L3 during the current one, the next tile's DMA\n"
    "             overlapped with the kernel (default for the family, also from its network files)\n"
    "  dory-gap8  upstream DORY's GAP8 board target: the cluster opened and closed around every inference,\n"
    "             a fork and the L1 buffer per layer, a blocking L3 read before each layer, every DMA\n"
    "             transfer waited for at once (blocking_dma_transfers), none overlapping the kernel\n"
    "             (default for any other --model: the code upstream DORY generates for it)\n"
    "\n"
    "RUN.yaml (configs/runs/*.yaml, documented in configs/runs/README.md) describes a run: network\n"
    "(block, gamma, bypass), input, crop, weights, seed, opp, cores, clocks (fc_mhz, cl_mhz, vdd_v for\n"
    "both supplies, fc_vdd_v, cl_vdd_v over it), tiles, deploy, l1_budget_bytes, l2_budget_bytes, frames,\n"
    "check, model, bn_bits, expected, trace (dir, sample_rate: as --trace-dir, --sample-rate), platform\n"
    "(configuration keys, as -p sets them) and power (power model keys, as -p power.KEY sets them; under\n"
    "--power FILE).\n"
    "Its relative paths (input, weights, model, expected, trace.dir) are relative to the file's folder.\n"
    "Options on the command line override the file. The platform is the built-in configuration, then the "
    "operating point (--opp, else the file's\n"
    "opp), the file's platform, cores and clocks, then --config, -p, --fc-mhz, --cl-mhz, --vdd,\n"
    "--fc-vdd, --cl-vdd and --cores (--print-config prints the result).\n"
    "Defaults: resblock, gamma 1.0, by-pass (none for depthwise), the synthetic image, synthetic weights\n"
    "of seed 1, the configuration's cores and clocks, the planner's tiles in L1 minus the cores' stacks\n"
    "(a --model: in DORY's 38,000-B L1 buffer), 1 frame, no check.\n"
    "\n"
    "Output (stdout): a header (network, params, input, tiles and L1 budget, deploy, clocks, cores), then "
    "per\n"
    "layer:\n"
    "  #, layer, dory    index, our name and DORY's generated name\n"
    "  kernel, tiles     the PULP-NN kernel (pulp_nn_ left out), the L2 -> L1 tiles it ran\n"
    "  MACs              multiply-accumulates\n"
    "  cycles, time_us   cluster cycles and microseconds between the layer's two markers\n"
    "  MAC/cyc           MACs / cycles (- for layers without MACs)\n"
    "  im2col%, matmul%  core-cycles in the im2col (pulp_nn_im2col*, pulp_nn_zero_mem*) and the matmul\n"
    "                    (pulp_nn_matmul*) code, as % of the layer's cycles x cores (- : neither ran)\n"
    "  dma_in, dma_out   cluster DMA bytes L2 -> L1 and L1 -> L2\n"
    "  dma_wait          core-cycles the cores waited on DMA (sum of all cores)\n"
    "  soc%              SoC (FC) cycles the cluster's bridge into the SoC domain moved a beat, of the "
    "layer's\n"
    "                    FC cycles: near 100 the SoC side (L2 on the FC clock) limits the layer\n"
    "  l3_bytes          HyperRAM -> L2 bytes moved during the layer (the next layer's weights)\n"
    "  l3_wait           cluster cycles core 0 waited for an L3 read (the part not hidden)\n"
    "  fc_mW, cl_mW      average power of the FC/SoC domain and of the cluster domain between the markers\n"
    "  energy_uJ         energy of both domains between the markers\n"
    "and an \"all layers\" row; a second table gives each core's busy/stall/sleep as % of the layer's\n"
    "cycles, and the FC's awake cycles. Then the inference: cluster cycles, ms and fps (from the first\n"
    "layer's start marker to the last layer's end), MAC/cycle against the peak (4 per core: 32 for 8\n"
    "cores), the two outputs raw and converted (steering = out0 x 0.0006, collision probability =\n"
    "sigmoid(out1 x 0.0006), NEMO_QUANTUM of the Crazyflie app; with synthetic weights they mean\n"
    "nothing; a --model prints its last layer's values instead: the int32 outputs before any host-side\n"
    "Sigmoid/LogSoftmax); with --frames > 1 a row per frame and the average (the layer tables are frame "
    "1's).\n"
    "Boot and set-up, and the offload, are reported apart; then the --check line.\n"
    "Power comes from the activity-based model of configs/power/gap8.yaml (configs/power/README.md:\n"
    "leakage by VDD, energy per event scaled by (V/1.2 V)^2, clock trees per core state; calibrated once,\n"
    "to 34 mW for gamma 0.125 without by-pass at the energy-efficient point): per layer, per inference\n"
    "(average power of each domain and in all, energy per inference) and for the whole run (with each\n"
    "domain's leakage). --power FILE and -p power.KEY=VALUE change its coefficients. --trace-dir DIR\n"
    "writes the run's power trace as a RocketLogger records it (channels I1/V1 the FC/SoC domain, I2/V2\n"
    "the cluster, DI1 the layer GPIO, DI2 the inference): power.rld, power.csv (the logger's CSV),\n"
    "power_tidy.csv, power.svg and report.json (the --json report), at --sample-rate (default 64000 Sps),\n"
    "each sample the exact energy of its window (traces/README.md \"The run's trace files\").\n"
    "--json prints all of it as one JSON document (fields: traces/README.md).\n"
    "A progress line goes to stderr after a second when stderr is a terminal.\n"
    "\n"
    "Exit status: 0 ok; 1 a --check or --expected mismatch (or the runner exited with a nonzero code: as "
    "exec maps\n"
    "it, 1 or 6..125 as they are, any other as 1); 2 bad command line, run file, configuration or input\n"
    "(unknown network, gamma not in the family, a PGM of the wrong size, missing or truncated weights, an\n"
    "ONNX graph outside the supported set, a plan that L1 or L2 cannot hold), before anything runs; 3 a "
    "guest fault; 4 --max-cycles reached;\n"
    "5 deadlock; 130 SIGINT or SIGTERM (the simulation stops after the current instruction and the report "
    "says\n"
    "how far it got: ended: interrupted).\n";

/// The range the platform schema gives cluster.cores: --cores takes the same.
const config::Param& cores_param() {
    const auto schema = gap8::schema();
    return schema[*config::find_leaf(schema, "cluster.cores")];
}

/// The message for a run that did not end as it should.
void report_end(const run::NetworkRunResult& r, const Gap8Params& platform, bool killed_by_gdb) {
    const RunResult& s = r.sim;
    switch (s.end) {
    case RunResult::End::Exited:
        if (s.exit_code != 0)
            std::cerr << fmt::format("gap8sim run: the runner exited with code {}\n", s.exit_code);
        break;
    case RunResult::End::Fault:
        if (s.fault)
            // The runner's symbols name the function of the faulting pc.
            std::cerr << "gap8sim run: "
                      << session::fault_message(*s.fault, run::runner_program(platform).elf, s.fault_core)
                      << "\n";
        break;
    case RunResult::End::Limit:
        std::cerr << fmt::format("gap8sim run: stopped after {} FC cycles (--max-cycles)\n", s.fc_cycles);
        break;
    case RunResult::End::Deadlock:
        std::cerr << "gap8sim run: deadlock: every core sleeps on its event unit and no event is pending\n";
        break;
    case RunResult::End::Interrupted:
        std::cerr << fmt::format("gap8sim run: {} after {} FC cycles\n",
                                 killed_by_gdb ? "killed by GDB" : "interrupted", s.fc_cycles);
        break;
    case RunResult::End::Paused:
    case RunResult::End::Breakpoint: break;
    }
}

/// The layer runner's L1 buffer (linked into its program, whatever the configuration): the most
/// --l1-budget-bytes can be.
int64_t runner_l1_buffer_bytes() {
    return run::runner_program(load_params(default_config())).memory.l1_heap_bytes;
}

/// The values of the command's own options, as parsed.
struct RunOptions {
    std::string network, input, weights, tiles, deploy, check, model, expected;
    int bn_bits = 0;
    int64_t l2_budget = 0;
    double gamma = 0;
    bool bypass = false, no_bypass = false, crop = false, json = false;
    uint64_t seed = 0, frames = 0, max_cycles = 0;
    uint32_t cores = 0;
    int64_t l1_budget = 0;
    std::string gdb;
};

void add_run_options(po::options_description& desc, RunOptions& o) {
    const config::Param& cores = cores_param();
    desc.add_options() //
        ("model", po::value(&o.model)->value_name("FILE.onnx|FILE.yaml"),
         "run this network instead of the family's: a NEMO-integerized ONNX graph (opset 7 to 11; NEMO "
         "exports 9), folded into DORY's layers as DORY reads it (kernels/onnx/README.md), or a network file "
         "(kernels/netfile/README.md)") //
        ("bn-bits", integer_option<int>(&o.bn_bits, "bn-bits", 32, 64)->value_name("32|64"),
         "with an ONNX --model: the width of the BN/ReLU constants k and lambda, DORY's --Bn_Relu_Bits "
         "(default 32); the kernels compute in that width") //
        ("expected", po::value(&o.expected)->value_name("DIR"),
         "compare every layer's output in L2 with DORY's DIR/out_layerN.txt (a --model's expected outputs); "
         "a mismatch names the layer, the first differing (h, w, c) and both values, exit 1") //
        ("network", po::value(&o.network)->value_name("NAME"),
         "resblock (the PULP-Dronet family, default) or depthwise (Tiny-PULP-Dronet v3 blocks)") //
        ("gamma", real_option(&o.gamma, "gamma", 0.0, 1.0, true)->value_name("G"),
         "channel multiplier: 0.125, 0.25, 0.5 or 1.0 (default 1.0)") //
        ("bypass", po::bool_switch(&o.bypass),
         "with the three 1x1 by-pass branches (default for resblock)")                       //
        ("no-bypass", po::bool_switch(&o.no_bypass), "without them (default for depthwise)") //
        ("input", po::value(&o.input)->value_name("FILE|synthetic"),
         "the family: an 8-bit binary PGM, 200x200 (larger with --crop), or synthetic: the built-in image "
         "(default); a --model: DORY's input.txt (*.txt), a PGM of the input's size, a raw HWC uint8 tensor "
         "of exactly its bytes, or synthetic (pseudo-random bytes from --seed)") //
        ("crop", po::bool_switch(&o.crop),
         "crop an image larger than 200x200 to its bottom-centre 200x200 window, as the deployed app does") //
        ("weights", po::value(&o.weights)->value_name("DIR"),
         "folder of DORY blobs <DoryName>_weights.hex (default: synthetic weights)") //
        ("seed", integer_option<uint64_t>(&o.seed, "seed", 0)->value_name("N"),
         "seed of the synthetic weights, 0 to 2^64-1 (default 1)") //
        ("cores",
         integer_option<uint32_t>(&o.cores, "cores", static_cast<uint32_t>(cores.min),
                                  static_cast<uint32_t>(cores.max))
             ->value_name("N"),
         fmt::format("cluster cores that run the layers, {} to {} (= -p cluster.cores=N; default: the "
                     "configuration's, 8)",
                     cores.min, cores.max)
             .c_str()) //
        ("l1-budget-bytes", integer_option<int64_t>(&o.l1_budget, "l1-budget-bytes", 1)->value_name("N"),
         fmt::format(
             "L1 bytes for tiles (default: the family L1 minus the cores' stacks, "
             "cluster.stack_core0_bytes and cluster.stack_other_bytes; a --model DORY's 38000); from 1 "
             "to the layer runner's L1 buffer, {} bytes (L1 minus the stacks of the 8 cores and the "
             "runtime's L1 data)",
             runner_l1_buffer_bytes())
             .c_str()) //
        ("l2-budget-bytes", integer_option<int64_t>(&o.l2_budget, "l2-budget-bytes", 1)->value_name("N"),
         "L2 bytes for the network's buffers (input, activations, weight buffers; DORY's --l2_buffer_size) "
         "instead of all the L2 after the runner's code and data; a layer that does not fit is an error "
         "naming it and the bytes, before anything runs") //
        ("tiles", po::value(&o.tiles)->value_name("planner|dory"),
         "the L2 -> L1 tiles: the project's planner (default) or DORY's generated ones (known for the two "
         "deployed networks: PULP-Dronet v3, resblock 1.0 by-pass, and Tiny-PULP-Dronet v3, depthwise "
         "0.125 no by-pass)") //
        ("deploy", po::value(&o.deploy)->value_name("v3|dory-gap8"),
         "how the application runs the layers: v3, the PULP-Dronet v3 fork (default for the family), or "
         "dory-gap8, upstream DORY's GAP8 board target (default for any other --model); see above") //
        ("frames", integer_option<uint64_t>(&o.frames, "frames", 1, session::kMaxFrames)->value_name("N"),
         fmt::format("inferences back to back, 1 to {} (default 1)", session::kMaxFrames).c_str()) //
        ("check", po::value(&o.check)->value_name("outputs|layers"),
         "compare the two outputs (outputs) or every layer's output tensor (layers) with ref::infer; a "
         "mismatch names the layer, the first differing (h, w, c) and both values, exit 1 (none: no check, "
         "the default)") //
        ("max-cycles", integer_option<uint64_t>(&o.max_cycles, "max-cycles", 1)->value_name("N"),
         "stop after N FC cycles (N >= 1), or the same time while the FC sleeps (default: no limit); exit "
         "4")                                                                                 //
        ("json", po::bool_switch(&o.json), "print everything as one JSON document on stdout") //
        ("gdb", po::value(&o.gdb)->value_name("[HOST:]PORT"), kGdbHelp);
}

/// `parse(text)`, a refusal becoming an error that names --option.
template <class T>
T parse_named(const char* option, T (*parse)(const std::string&), const std::string& text) {
    try {
        return parse(text);
    } catch (const std::invalid_argument& e) {
        throw po::error(fmt::format("--{}: {}", option, e.what()));
    }
}

/// What the command line chose (only the options given).
session::RunChoices command_line_choices(const po::variables_map& vm, const RunOptions& o) {
    session::RunChoices c;
    // An empty path is a mistake (an unset variable), never "the default": synthetic is written out.
    for (const char* option : {"input", "weights", "model", "expected"})
        if (vm.count(option) && vm[option].as<std::string>().empty())
            throw po::error(fmt::format("--{}: an empty path{}", option,
                                        std::string(option) == "input" ? " (synthetic: the built-in input)"
                                        : std::string(option) == "weights" ? " (leave --weights out for "
                                                                             "synthetic weights)"
                                                                           : ""));
    if (vm.count("network")) c.network = o.network;
    if (vm.count("gamma")) c.gamma = o.gamma;
    if (o.bypass && o.no_bypass) throw po::error("--bypass and --no-bypass are mutually exclusive");
    if (o.bypass || o.no_bypass) c.bypass = o.bypass;
    if (vm.count("input")) c.input = o.input;
    if (o.crop) c.crop = true;
    if (vm.count("weights")) c.weights = o.weights;
    if (vm.count("seed")) c.seed = o.seed;
    if (vm.count("tiles")) c.tiles = parse_named("tiles", session::parse_tiles, o.tiles);
    if (vm.count("deploy")) c.deploy = parse_named("deploy", session::parse_deploy, o.deploy);
    if (vm.count("l1-budget-bytes")) {
        c.l1_budget_bytes = o.l1_budget;
        c.l1_budget_origin = "--l1-budget-bytes";
    }
    if (vm.count("frames")) c.frames = o.frames;
    if (vm.count("check")) c.check = parse_named("check", session::parse_check, o.check);
    if (vm.count("model")) c.model = o.model;
    if (vm.count("bn-bits")) {
        if (o.bn_bits != 32 && o.bn_bits != 64)
            throw po::error(fmt::format("--bn-bits {}: 32 or 64", o.bn_bits));
        c.bn_bits = o.bn_bits;
    }
    if (vm.count("expected")) c.expected = o.expected;
    return c;
}

} // namespace

int run_command(int argc, char** argv) {
    RunOptions o;
    ConfigOptions config_options;
    config_options.power_keys = true;
    PowerOptions power_options;
    ObserverOptions observer_options;
    po::options_description desc("Options");
    add_run_options(desc, o);
    power_options.add_to(desc);
    observer_options.add_to(desc);
    config_options.add_to(desc);
    po::variables_map vm;
    if (!parse_command_line(argc, argv, desc, {"run_file"}, vm, kUsage)) return 0;

    // The run file, then the command line over it.
    session::NetworkRequest request;
    if (vm.count("run_file")) request.choices = session::read_run_file(vm["run_file"].as<std::string>());
    request.choices.merge(command_line_choices(vm, o));
    // The run file's trace, under --trace-dir and --sample-rate.
    if (!power_options.trace_dir) power_options.trace_dir = request.choices.trace_dir;
    if (!vm.count("sample-rate") && request.choices.sample_rate_Hz) {
        if (!power_options.trace_dir)
            throw po::error(request.choices.sample_rate_origin +
                            " is the rate of the power trace: it needs trace.dir (or --trace-dir DIR)");
        power_options.sample_rate_Hz = *request.choices.sample_rate_Hz;
    }

    config::Config cfg = config_options.preset_base(request.choices.opp); // --opp over the run file's opp:
    session::apply_platform(cfg, request.choices.platform);
    cfg = config_options.resolve(std::move(cfg));
    if (vm.count("cores")) cfg.apply_override(fmt::format("cluster.cores={}", o.cores), "--cores");
    power_options.check();
    if (vm.count("sample-rate") && !power_options.trace_dir)
        throw po::error("--sample-rate is the rate of the power trace: it needs --trace-dir DIR");
    const config::Config power_cfg = power_options.resolve(config_options.overrides, request.choices.power);
    if (config_options.print_config) {
        std::cout << cfg.dump_yaml() << power_cfg.dump_yaml();
        return 0;
    }
    request.platform = load_params(cfg);
    request.power = power::load_power_params(power_cfg);
    request.max_fc_cycles = o.max_cycles;
    request.l2_budget_bytes = vm.count("l2-budget-bytes")
                                  ? o.l2_budget
                                  : request.choices.l2_budget_bytes.value_or(0); // over the file's
    request.trace_dir = power_options.trace_dir;
    request.sample_rate_Hz = power_options.sample_rate_Hz;
    run::RunSpec spec;
    // The trace's checks after the input's (a refused input creates no folder), before the simulation; the
    // preflight holds the folder's lock until the set is written.
    std::optional<trace::TracePreflight> traces;
    try {
        spec = session::prepare_network_run(request); // the checks before the run, the inputs read once
        if (request.trace_dir) {
            traces.emplace(session::preflight_traces(spec, *request.trace_dir));
            spec.max_trace_samples = traces->max_samples;
        }
    } catch (const session::RequestError& e) {
        throw po::error(e.what());
    }
    // The profile's and the timelines' files, opened before the run.
    std::shared_ptr<session::RunObservers> observers;
    if (const session::ObserverRequest obs = observer_options.request(); obs.any())
        observers = session::network_observers(spec, obs);
    for (const std::string& w :
         power::power_sum_warnings(spec.power, session::power_sum_point(spec.platform)))
        warn(w);

    // Progress on long runs, when a person is watching stderr (as exec does).
    ProgressLine line;
    auto progress = [&](uint64_t fc_cycles) {
        line.update(
            [&](double s) { return fmt::format("{:.1f} M FC cycles, {:.0f} s ", fc_cycles / 1e6, s); });
    };
    // --gdb listens from here, once the request is known good; the runner ELF's symbols are in
    // build/kernels/target (kernels/README.md).
    const std::unique_ptr<session::GdbSession> gdb = gdb_session(vm, o.gdb);
    // SIGINT/SIGTERM stop the simulation after the current instruction; the report says how far it got.
    auto interruptible = [&gdb](Gap8Soc& soc) -> std::shared_ptr<void> {
        auto interrupt = std::make_shared<InterruptibleRun>(soc.scheduler(), soc.fc().hart().clock);
        if (!gdb) return interrupt;
        return std::make_shared<std::pair<std::shared_ptr<void>, std::shared_ptr<void>>>(interrupt,
                                                                                         gdb->attach(soc));
    };
    const run::NetworkRunResult result = run::run_network(spec, progress, interruptible);
    line.keep();
    const std::string observers_error = observers ? observers->error() : "";

    int status = exit_status(result.sim);
    if (status == 0 && result.mismatch) status = kExitCheckMismatch;
    const session::ReportOptions report = session::report_options(spec, result, status, request.trace_dir);
    const bool traced = report.trace_written;
    const nlohmann::ordered_json json =
        with_build_info(session::network_run_json(result, spec, report, request.trace_dir));
    // The trace files first, each whole under a staged name (a signal now removes them and exits 130,
    // before any report is printed); then, signals held off to the end, the five published at once and
    // the report, so that the folder holds the whole set or none and the status printed is the one
    // returned.
    std::optional<trace::StagedFiles> staged;
    if (traced) staged.emplace(session::stage_network_traces(*request.trace_dir, result, json));
    defer_interrupts_to_exit();
    if (staged) staged->publish();
    if (o.json)
        std::cout << json.dump(2) << "\n";
    else
        std::cout << fmt::format("gap8sim  {} (commit {})\n", build_version(), build_commit())
                  << session::network_report_text(result, report);
    std::cout.flush();
    report_end(result, spec.platform, gdb && gdb->killed());
    if (!observers_error.empty()) {
        std::cerr << "gap8sim: " << observers_error << "\n";
        if (status == 0) status = kExitUsage;
    }
    if (request.trace_dir && !traced)
        warn(fmt::format("no trace written: {} ({} of {} frames finished)", session::kTraceNotWritten,
                         result.frames.size(), result.frames_requested));
    if (traced && !o.json)
        std::cerr << fmt::format("trace: {} samples at {} Sps in {}/ (power.rld, power.csv, "
                                 "power_tidy.csv, power.svg, report.json)\n",
                                 result.power_series.samples(), spec.sample_rate_Hz, *request.trace_dir);
    // Layers shorter than a sample: DI1 cannot mark them (the comment lists them for gap8sim trace).
    if (traced)
        if (std::string w = run::marker_resolution_warning(result, spec.sample_rate_Hz); !w.empty()) warn(w);
    return status;
}

} // namespace gap8::cli
