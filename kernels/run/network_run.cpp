// run_network: the deployment image on the simulated GAP8, and the per-layer results read at the layer
// markers.
#include "kernels/run/network_run.h"

#include <algorithm>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "kernels/deploy/image.h"
#include "kernels/net/family.h"
#include "kernels/plan/dory_tiles.h"
#include "kernels/plan/plan.h"
#include "kernels/ref/image.h"
#include "kernels/ref/infer.h"
#include "kernels/run/markers.h"
#include "kernels/run/power_run.h"
#include "kernels/run/runner_program.h"
#include "kernels/weights/dory_blob.h"
#include "kernels/weights/synthetic.h"
#include "platform/gap8/l3_clock.h"

namespace gap8::run {

namespace {

std::vector<plan::L1Tiling> choose_tilings(const plan::NetworkPlan& plan, Tiles tiles) {
    std::vector<plan::L1Tiling> out;
    if (tiles == Tiles::Planner) {
        for (const plan::LayerPlan& l : plan.layers)
            out.push_back(l.tiling);
    } else {
        const std::vector<plan::TileComparison> cmp = plan::compare_with_dory(plan);
        if (cmp.empty())
            throw std::runtime_error(
                fmt::format("--tiles dory: DORY's generated tiles are known for "
                            "resblock-g1.0-bypass and depthwise-g0.125-nobypass only, not {}",
                            plan.net.id));
        for (const plan::TileComparison& c : cmp)
            out.push_back(c.dory);
    }
    for (size_t i = 0; i < out.size(); ++i)
        if (!out[i].fits)
            throw std::runtime_error(fmt::format(
                "L1: layer {} {} ({}): no tile fits the L1 budget of {} bytes (the smallest needs {} bytes)",
                i, plan.net.layers[i].name, plan.net.layers[i].dory_name, plan.limits.l1_budget_bytes(),
                out[i].footprint_bytes));
    return out;
}

/// The first element where the simulated layer output differs from the reference, if any.
std::optional<Mismatch> compare_layer(const net::Layer& l, int index, const std::vector<uint8_t>& got,
                                      const ref::LayerResult& want) {
    if (l.op == net::Op::Linear) {
        for (size_t i = 0; i < want.raw.size(); ++i) {
            int32_t v = 0;
            std::memcpy(&v, got.data() + 4 * i, 4);
            if (v != want.raw[i]) return Mismatch{index, l.name, 0, 0, int(i), v, want.raw[i]};
        }
        return std::nullopt;
    }
    for (size_t i = 0; i < want.out.data.size(); ++i)
        if (got[i] != want.out.data[i]) {
            const int c = int(i % size_t(l.out.c)), px = int(i / size_t(l.out.c));
            return Mismatch{index, l.name, px / l.out.w, px % l.out.w, c, got[i], want.out.data[i]};
        }
    return std::nullopt;
}

/// A layer's output bytes as values: int32 of a raw linear layer, else uint8.
std::vector<int64_t> values_of(const net::Layer& l, const std::vector<uint8_t>& bytes) {
    std::vector<int64_t> v;
    if (l.op == net::Op::Linear && l.out_int32) {
        for (int i = 0; i < l.out.c; ++i) {
            int32_t x = 0;
            std::memcpy(&x, bytes.data() + 4 * size_t(i), 4);
            v.push_back(x);
        }
    } else {
        v.assign(bytes.begin(), bytes.begin() + std::min<size_t>(bytes.size(), size_t(l.out.elements())));
    }
    return v;
}

/// The first element where the simulated layer output differs from DORY's expected one, if any.
std::optional<Mismatch> compare_values(const net::Layer& l, int index, const std::vector<uint8_t>& got,
                                       const std::vector<int64_t>& want) {
    const std::vector<int64_t> have = values_of(l, got);
    for (size_t i = 0; i < want.size() && i < have.size(); ++i)
        if (have[i] != want[i]) {
            const int c = int(i % size_t(l.out.c)), px = int(i / size_t(l.out.c));
            return Mismatch{index, l.name, px / l.out.w, px % l.out.w, c, have[i], want[i]};
        }
    return std::nullopt;
}

/// CPU time of this thread (the simulator is single-threaded).
double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

} // namespace

Deployment deploy_network(const RunSpec& spec) {
    if (spec.frames < 1) throw std::runtime_error("--frames: at least one inference");
    Deployment d;
    d.net = spec.model ? spec.model->net : net::build_network(spec.variant);
    const net::Network& net = d.net;
    d.input = spec.input_tensor           ? *spec.input_tensor
              : spec.input == "synthetic" ? ref::synthetic_image()
                                          : ref::load_input_image(spec.input, spec.crop);
    if (!(d.input.shape == net.input))
        throw std::runtime_error(fmt::format("{}: the input is {}x{}x{}, the network takes {}x{}x{}",
                                             spec.input, d.input.shape.h, d.input.shape.w, d.input.shape.c,
                                             net.input.h, net.input.w, net.input.c));
    d.params = spec.model                 ? spec.model->params
               : spec.params              ? *spec.params
               : spec.weights_dir.empty() ? weights::synthetic_params(net, spec.seed)
                                          : weights::load_dory_params(net, spec.weights_dir);

    // The tiles must fit the runner's L1 buffer: L1 minus every core's stack (the runner reserves all eight,
    // so that one program serves any core count) and the runtime's L1 data.
    d.program = runner_program(spec.platform);
    const int64_t heap = d.program.memory.l1_heap_bytes;
    if (spec.l1_budget_bytes > heap)
        throw std::runtime_error(
            fmt::format("L1 budget {} bytes: the layer runner's L1 buffer holds at most {} bytes "
                        "(L1 minus the stacks of the 8 cores and the runtime's L1 data)",
                        spec.l1_budget_bytes, heap));
    plan::PlannerLimits limits = plan::planner_limits(spec.platform);
    // The family (also from its network files) keeps the planner's default (L1 minus the stacks); any other
    // network DORY's (its L1 buffer).
    const int64_t default_budget = net.family ? limits.l1_budget_bytes() : plan::kDoryL1BufferBytes;
    limits.l1_budget_override_bytes =
        spec.l1_budget_bytes ? spec.l1_budget_bytes : std::min(default_budget, heap);
    const plan::NetworkPlan plan = plan::plan_network(net, limits);
    d.cores = limits.cores;
    d.l1_budget_bytes = limits.l1_budget_bytes();

    deploy::ImageSpec is;
    is.net = &net;
    is.params = &d.params;
    is.input = &d.input;
    is.tilings = choose_tilings(plan, spec.tiles);
    is.cores = limits.cores;
    is.frames = spec.frames;
    d.deploy = spec.deploy.value_or(deploy::default_deploy_style(net));
    is.deploy = d.deploy;
    // The family's camera buffer (the 324x244 frame is captured into it, workload.md A.5); a model's input
    // buffer is its input unless it says otherwise.
    is.input_buffer_bytes = net.input_buffer_bytes ? net.input_buffer_bytes : int64_t(d.input.data.size());
    deploy::RunnerMemory memory = d.program.memory;
    if (spec.l2_budget_bytes) {
        const uint64_t end = uint64_t(memory.l2_free_base) + uint64_t(spec.l2_budget_bytes);
        if (end < memory.l2_end) memory.l2_end = uint32_t(end);
    }
    try {
        d.img = deploy::build_image(is, memory);
    } catch (const std::runtime_error& e) {
        if (!spec.l2_budget_bytes || std::string_view(e.what()).find("L2 overflow") == std::string_view::npos)
            throw;
        throw std::runtime_error(
            fmt::format("{} (--l2-budget-bytes {} caps the L2 for the network's buffers)", e.what(),
                        spec.l2_budget_bytes));
    }
    return d;
}

NetworkRunResult run_network(const RunSpec& spec, const Progress& progress, const BeforeRun& before_run) {
    if (spec.check == Check::Expected && spec.model && spec.expected.size() != spec.model->net.layers.size())
        throw std::runtime_error(fmt::format("--expected {}: {} layers of expected outputs for {} layers",
                                             spec.expected_dir, spec.expected.size(),
                                             spec.model->net.layers.size()));
    Deployment d = deploy_network(spec);
    // The runner streams the L3 blobs through the HyperRAM: a clock too slow for it would fault mid-run.
    if (!d.img.l3_bytes.empty())
        if (const std::string why = l3_clock_problem(spec.platform); !why.empty())
            throw std::runtime_error(why);
    NetworkRunResult r;
    r.net = d.net;
    const net::Network& net = r.net;
    const ref::Tensor& input = d.input;
    const net::NetParams& params = d.params;
    const RunnerProgram& program = d.program;
    const deploy::DeployImage& img = d.img;
    r.input_name = spec.input;
    if (spec.model) r.model_file = spec.model->file;
    r.params_source = params.source;
    r.tiles = spec.tiles;
    r.deploy = d.deploy;
    r.deploy_defaulted = !spec.deploy.has_value();
    r.cores = d.cores;
    r.l1_budget_bytes = d.l1_budget_bytes;
    r.fc_vdd_v = spec.platform.clocks.fc_vdd_v;
    r.cl_vdd_v = spec.platform.clocks.cl_vdd_v;

    // The reference, before the simulation, so that a --check needs no second pass.
    std::optional<ref::InferResult> expected;
    if (spec.check == Check::Outputs || spec.check == Check::Layers)
        expected = ref::infer(net, params, input);

    Gap8Soc soc(spec.platform, nullptr);
    load_runner(soc, program, img);
    MarkerLog markers(soc, int(net.layers.size()));
    if (spec.check == Check::Layers || spec.check == Check::Expected) {
        markers.on_layer_end([&](int frame, int layer) {
            if (frame != 0 || r.mismatch) return;
            const net::Layer& l = net.layers[size_t(layer)];
            const std::vector<uint8_t> got =
                read_l2(soc, img.layer_output_l2[size_t(layer)], uint32_t(l.out_bytes()));
            r.mismatch = spec.check == Check::Layers
                             ? compare_layer(l, layer, got, expected->layers[size_t(layer)])
                             : compare_values(l, layer, got, spec.expected[size_t(layer)]);
        });
    }
    // The next frame's input: the camera would capture it into the input buffer while the FC waits; the
    // buffer is reused by later layers' data, so it is written again (no camera is modelled: it takes no
    // time).
    markers.on_frame_end([&](int) { write_l2(soc, img.placement.input.addr, input.data); });
    // Power: the model reads the registry at every marker edge (each layer's energy) and, with a sample
    // rate, at every sample boundary through the scheduler's hook.
    const power::PowerPoint point = power_point(soc);
    const power::PowerModel model(spec.power, point, soc.activity());
    markers.set_power_model(model);
    r.fc_leakage_W = model.fc_leakage_W();
    r.cl_leakage_W = model.cl_leakage_W();
    std::optional<power::PowerSampler> sampler;
    if (spec.sample_rate_Hz > 0) {
        trace::TraceInfo info;
        info.sample_rate_Hz = spec.sample_rate_Hz;
        sampler.emplace(model, info.sample_period_ps());
        sampler->set_max_windows(spec.max_trace_samples);
        soc.scheduler().add_hook(*sampler);
    }
    const power::PowerSnapshot start = model.snapshot(0);
    const FinishObservers finish_observers = spec.observers ? spec.observers(soc, program.elf, net) : nullptr;
    const std::shared_ptr<void> guard = before_run ? before_run(soc) : nullptr;
    const double cpu0 = thread_cpu_seconds();
    r.sim = soc.run(spec.max_fc_cycles ? spec.max_fc_cycles : UINT64_MAX, progress);
    r.sim_cpu_seconds = thread_cpu_seconds() - cpu0;
    r.instructions = soc.fc().hart().stats.instructions();
    for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
        r.instructions += soc.cluster().core(i).hart().stats.instructions();
    r.end_ps = r.sim.time_ps;
    if (finish_observers) finish_observers(r.end_ps);
    r.fc_clock = soc.fc_domain();
    r.cl_clock = soc.cluster().domain();
    r.fc_cycles_total = r.sim.fc_cycles;
    r.energy = model.energy(start, model.snapshot(r.end_ps));
    if (sampler) {
        sampler->finish(r.end_ps);
        std::vector<std::string> names;
        for (const net::Layer& l : net.layers)
            names.push_back(l.name);
        r.power_series = power_series(*sampler, spec.sample_rate_Hz, point, markers.layer_edge_times(),
                                      markers.frame_edge_times(), names);
    }
    r.frames_requested = spec.frames;
    // Each finished frame's outputs: the FC copied them to its result slot before it lowered the frame pad.
    auto read_outputs = [&] {
        const net::Layer& last = net.layers.back();
        for (size_t f = 0; f < r.frames.size(); ++f) {
            const std::vector<uint8_t> out =
                read_l2(soc, img.result_l2 + img.output_bytes * uint32_t(f), img.output_bytes);
            FrameResult& fr = r.frames[f];
            fr.output_values = values_of(last, out);
            if (fr.output_values.size() >= 2 && last.op == net::Op::Linear && last.out_int32)
                fr.outputs[0] = int32_t(fr.output_values[0]), fr.outputs[1] = int32_t(fr.output_values[1]);
        }
    };
    if (r.sim.end != RunResult::End::Exited) {
        markers.fill_finished(r, net, img);
        read_outputs();
        return r;
    }
    if (r.sim.exit_code != 0)
        throw std::runtime_error(fmt::format("the layer runner exited with {} (its output: {})",
                                             r.sim.exit_code, soc.stdout_device().output()));
    markers.fill(r, net, img);
    read_outputs();
    r.network_ended = int(r.frames.size()) == spec.frames;
    if (spec.check == Check::Outputs && !r.mismatch) {
        for (size_t f = 0; f < r.frames.size() && !r.mismatch; ++f)
            for (int i = 0; i < 2; ++i)
                if (r.frames[f].outputs[i] != expected->outputs[size_t(i)]) {
                    r.mismatch = Mismatch{
                        -1, "outputs", 0, 0, i, r.frames[f].outputs[i], expected->outputs[size_t(i)]};
                    break;
                }
    }
    r.checked = spec.check != Check::None && !r.mismatch && r.network_ended;
    return r;
}

} // namespace gap8::run
