#pragma once
// One or more inferences of a Tiny-PULP-Dronet variant on the simulated GAP8: what to run (RunSpec), and what
// each layer cost (NetworkRunResult). The network runs as the deployed application runs it: the FC offloads
// the whole inference to the cluster, the DORY-style runner executes the layers with the PULP-NN kernels,
// weights stream from L3 (HyperRAM, through the FC's uDMA); the runner toggles a GPIO at every layer boundary
// and the per-layer numbers are the activity between two edges.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kernels/deploy/image.h"
#include "kernels/net/layer_params.h"
#include "kernels/net/network.h"
#include "kernels/ref/tensor.h"
#include "kernels/run/runner_program.h"
#include "platform/gap8/params.h"
#include "platform/gap8/soc.h"
#include "sim/power/power_config.h"
#include "sim/power/power_model.h"
#include "sim/tracing/power_series.h"

namespace gap8::run {

/// Which L2 -> L1 tiles run: the project's planner (plan/l1_tiling.cpp) or DORY's generated ones
/// (plan/dory_tiles.cpp, known for the two deployed networks only).
enum class Tiles { Planner, Dory };
/// What --check compares with ref::infer (Outputs, Layers), or --expected with a DORY folder of expected
/// per-layer outputs (Expected).
enum class Check { None, Outputs, Layers, Expected };

/// A network read from a file (an ONNX graph or a network YAML), with its parameters: run instead of the
/// family's variant, weights and seed.
struct ModelNetwork {
    std::string file;
    net::Network net;
    net::NetParams params;
};

/// What finishes the observers once the run ended at `end_ps`, while the SoC still exists (they read it).
using FinishObservers = std::function<void(TimePs end_ps)>;
/// Attaches observers (the profile, the timeline) to the SoC once the runner is loaded, before the run: it
/// gets the runner's ELF (its symbols) and the network (its layers' names), and returns what finishes them.
/// The caller keeps what it attaches alive until then.
using AttachObservers =
    std::function<FinishObservers(Gap8Soc& soc, const loader::ElfImage& runner, const net::Network& net)>;

struct RunSpec {
    net::Variant variant;
    std::string input = "synthetic"; ///< "synthetic" or a PGM path
    bool crop = false;               ///< take the app's bottom-centre 200x200 window of a larger image
    std::string weights_dir;         ///< DORY blobs; empty: synthetic parameters from `seed`
    uint64_t seed = 1;               ///< synthetic parameters
    int64_t l1_budget_bytes = 0;     ///< 0: L1 minus the stacks (the planner's default)
    int64_t l2_budget_bytes = 0;     ///< 0: all the L2 after the runner's code and data; else at most this
    Tiles tiles = Tiles::Planner;
    /// How the application runs the layers; nullopt: the network's default (deploy::default_deploy_style).
    std::optional<deploy::DeployStyle> deploy;
    int frames = 1; ///< inferences back to back
    Check check = Check::None;
    Gap8Params platform;        ///< clocks, cores (cluster.cores) and every other platform parameter
    uint64_t max_fc_cycles = 0; ///< 0: no limit
    power::PowerParams power = power::default_power_params(); ///< the model's coefficients (configs/power/)
    uint32_t sample_rate_Hz = 0;    ///< the power trace's rate (RocketLogger rates); 0: no trace sampled
    uint64_t max_trace_samples = 0; ///< the sampler's limit (power::SampleLimitReached beyond); 0: none
    std::shared_ptr<const ModelNetwork> model; ///< set: this network (variant, weights_dir, seed unused)
    std::optional<ref::Tensor> input_tensor;   ///< set: the input as read (once), `input` names it
    std::optional<net::NetParams> params; ///< set: the parameters as read (once), `weights_dir` names them
    /// Check::Expected: every layer's expected output in HWC order (uint8 values, int32 for a raw linear).
    std::vector<std::vector<int64_t>> expected;
    std::string expected_dir;  ///< where they were read, for the report
    AttachObservers observers; ///< set: called before the run (after the markers and the power sampler)
};

/// Cluster cycles of one core between two layer markers.
struct CoreCycles {
    uint64_t busy = 0;  ///< issuing instructions
    uint64_t stall = 0; ///< stalled (load use, TCDM contention, L2 latency, icache, ...)
    uint64_t sleep = 0; ///< clock-gated in p.elw (barriers, DMA waits, the dispatch)
};

struct LayerStats {
    int index = 0;
    std::string name, dory_name; ///< "B1.conv1", "ConvBNRelu2"
    std::string kernel;          ///< "pulp_nn_conv_Ho_parallel", ...
    int tiles = 1;
    int64_t macs = 0;
    TimePs start_ps = 0, end_ps = 0; ///< the layer's two GPIO edges
    uint64_t cluster_cycles = 0;     ///< end - start at the cluster clock
    uint64_t fc_cycles = 0;          ///< end - start at the FC clock
    uint64_t fc_awake_cycles = 0;    ///< FC cycles not asleep (serving L3 requests)
    uint64_t im2col_cycles = 0; ///< core-cycles in im2col code (pulp_nn_im2col*, pulp_nn_zero_mem), all cores
    uint64_t matmul_cycles = 0; ///< core-cycles in the matmul (pulp_nn_matmul*), all cores
    uint64_t dma_in_bytes = 0, dma_out_bytes = 0; ///< cluster DMA, L2 -> L1 and L1 -> L2
    uint64_t dma_wait_cycles =
        0; ///< core-cycles the cores spent waiting for DMA transfers (dory_dma_barrier), all cores
    /// core-cycles the cores slept on a full MCHAN command queue (their command-word stores), all cores,
    /// counted in the layer in which each resumes
    uint64_t dma_queue_wait_cycles = 0;
    uint64_t l3_bytes = 0;       ///< HyperRAM -> L2 bytes moved during the layer (the next layer's weights)
    uint64_t l3_wait_cycles = 0; ///< cluster cycles core 0 waited for an L3 read (not hidden)
    /// SoC cycles the cluster's SoC bridge moved a beat (sim/mem/soc_bridge.h): of fc_cycles, the share of
    /// the layer in which the SoC side carried the cluster's L2 and APB traffic
    uint64_t soc_busy_cycles = 0;
    std::vector<CoreCycles> cores; ///< one per cluster core that runs
    power::DomainEnergy energy;    ///< of each domain between the two edges (the power model)
};

struct FrameResult {
    std::vector<LayerStats> layers;
    int32_t outputs[2] = {0, 0};        ///< raw int32 (steering, collision logit): the family's
    std::vector<int64_t> output_values; ///< the last layer's whole output (int32 or uint8 values)
    TimePs start_ps = 0, end_ps = 0;    ///< first layer's start marker to last layer's end marker
    uint64_t cluster_cycles = 0, fc_cycles = 0;
    power::DomainEnergy energy; ///< the sum of its layers'
    /// The same energy by what it pays for (power::PowerModel::breakdown), first marker to last.
    std::vector<std::pair<std::string, power::DomainEnergy>> energy_parts;
};

/// A --check mismatch: the first differing element.
struct Mismatch {
    int layer = 0;    ///< index; -1 for the outputs
    std::string name; ///< layer name
    int h = 0, w = 0, c = 0;
    int64_t simulated = 0, expected = 0;
};

struct NetworkRunResult {
    net::Network net;
    std::string model_file;    ///< a model's file; empty: the family's variant
    std::string params_source; ///< "synthetic seed 1" or the weights folder
    std::string input_name;    ///< "synthetic" or the file
    Tiles tiles = Tiles::Planner;
    deploy::DeployStyle deploy = deploy::DeployStyle::V3; ///< the style that ran
    bool deploy_defaulted = true;                         ///< the network's default (no --deploy, no deploy:)
    int cores = 8;
    /// The run's two clock domains as they ended it (every frequency change in them): the report asks
    /// them for the frequencies and for time <-> cycles.
    ClockDomain fc_clock{"soc", 1}, cl_clock{"cluster", 1};
    double fc_vdd_v = 0, cl_vdd_v = 0; ///< the supplies (no effect on timing)
    int64_t l1_budget_bytes = 0;
    /// Boot and network set-up: time 0 to the first offload; nullopt if the run stopped before it.
    std::optional<TimePs> setup_ps;
    /// The first offload to the first layer's start marker; nullopt if the run stopped before that marker.
    std::optional<TimePs> offload_ps;
    int frames_requested = 1; ///< RunSpec::frames
    /// The runner ran every requested frame and exited: `frames` holds them all. Otherwise (--max-cycles, a
    /// signal, a fault, a deadlock) `frames` holds those that finished before the run stopped.
    bool network_ended = false;
    TimePs end_ps = 0; ///< the whole simulated run
    uint64_t fc_cycles_total = 0;
    uint64_t instructions = 0;        ///< simulated instructions, the FC's and every cluster core's
    double sim_cpu_seconds = 0;       ///< host CPU time of the simulation itself (Gap8Soc::run)
    std::vector<FrameResult> frames;  ///< the frames that finished, in order (network_ended: every one)
    RunResult sim;                    ///< how the simulation ended
    std::optional<Mismatch> mismatch; ///< set by a failed --check
    bool checked = false;             ///< a --check ran and found no mismatch
    power::DomainEnergy energy;       ///< the whole run, time 0 to end_ps
    double fc_leakage_W = 0, cl_leakage_W = 0; ///< at the supplies (the cluster's while powered)
    trace::PowerSeries power_series;           ///< the sampled waveform (spec.sample_rate_Hz > 0), else empty
};

/// Everything before the simulation: the network, its parameters and input, the runner program and the
/// deployment image (plan, tiles, L2 placement, L3 blobs).
struct Deployment {
    net::Network net;
    net::NetParams params;
    ref::Tensor input;
    RunnerProgram program;
    deploy::DeployImage img;
    deploy::DeployStyle deploy = deploy::DeployStyle::V3; ///< the style in the image
    int cores = 8;
    int64_t l1_budget_bytes = 0;
};

/// Reads and deploys what `spec` names; throws std::runtime_error with a clear message for a bad input,
/// missing weights, or an L2 or L1 that cannot hold the network (naming the layer and the bytes).
Deployment deploy_network(const RunSpec& spec);

/// Progress: FC cycles done so far.
using Progress = std::function<void(uint64_t fc_cycles)>;
/// Called with the SoC once it is built and loaded, before it runs; what it returns is kept until the run
/// ends (the command line's interrupt handling: a SIGINT stops the scheduler, and the run ends Interrupted).
using BeforeRun = std::function<std::shared_ptr<void>(Gap8Soc&)>;

/// Builds the deployment image (throws std::runtime_error with a clear message for a bad input, an L2 or L1
/// that cannot hold the plan, missing weights: before anything runs), simulates, collects per-layer
/// results and, with spec.check, compares with ref::infer.
NetworkRunResult run_network(const RunSpec& spec, const Progress& progress = {},
                             const BeforeRun& before_run = {});

} // namespace gap8::run
