#include "sim/session/network_session.h"

#include <fmt/format.h>

#include "kernels/net/family.h"
#include "kernels/ref/image.h"
#include "kernels/weights/dory_blob.h"
#include "sim/session/model_source.h"
#include "sim/session/request_error.h"
#include "sim/session/run_checks.h"
#include "sim/tracing/run_traces.h"

namespace gap8::session {

namespace {

/// `to` = the choice, when one was made (else RunSpec's default stays).
template <class T, class U>
void take(T& to, const std::optional<U>& choice) {
    if (choice) to = static_cast<T>(*choice);
}

/// The choices over RunSpec's defaults; a --model and its input and expected outputs read.
run::RunSpec make_spec(const NetworkRequest& request) {
    const RunChoices& c = request.choices;
    run::RunSpec spec;
    spec.platform = request.platform;
    spec.variant = net::make_variant(c.network.value_or("resblock"), c.gamma.value_or(spec.variant.gamma),
                                     c.bypass == true, c.bypass == false);
    take(spec.input, c.input);
    take(spec.crop, c.crop);
    take(spec.weights_dir, c.weights);
    take(spec.seed, c.seed);
    take(spec.tiles, c.tiles);
    spec.deploy = c.deploy; // unset: the network's default (deploy::default_deploy_style)
    take(spec.l1_budget_bytes, c.l1_budget_bytes);
    take(spec.frames, c.frames);
    take(spec.check, c.check);
    spec.max_fc_cycles = request.max_fc_cycles;
    if (c.model) {
        if (c.network || c.gamma || c.bypass || c.weights || c.crop)
            throw RequestError("--model names the network and its parameters: --network, --gamma, --bypass, "
                               "--no-bypass, --weights and --crop are the family's");
        if (spec.check != run::Check::None)
            throw RequestError(
                "--check compares with ref::infer of the family; a --model is checked with --expected DIR");
        if (c.bn_bits && !is_onnx(*c.model))
            throw RequestError(
                "--bn-bits is the width of an ONNX --model's constants; a network file gives its own "
                "(network.bn_bits)");
        spec.model = load_model(*c.model, c.bn_bits.value_or(32));
        spec.input_tensor = load_model_input(spec.input, spec.model->net.input, spec.seed);
    } else if (c.bn_bits) {
        throw RequestError("--bn-bits is the width of an ONNX --model's constants (the family's are 64-bit)");
    }
    if (c.expected) {
        if (!c.model)
            throw RequestError("--expected DIR compares a --model's layers with DORY's expected outputs");
        spec.check = run::Check::Expected;
        spec.expected_dir = *c.expected;
        spec.expected = load_expected(*c.expected, spec.model->net);
    }
    spec.l2_budget_bytes = request.l2_budget_bytes;
    spec.power = request.power;
    if (request.trace_dir) spec.sample_rate_Hz = request.sample_rate_Hz;
    return spec;
}

/// The family's input image and DORY weights, read here once and kept in the spec (a model's are read
/// already): run_network does not read them again, so a pipe or a FIFO serves as --input.
void read_family_inputs(run::RunSpec& spec) {
    if (spec.model) return;
    if (spec.input != "synthetic") spec.input_tensor = ref::load_input_image(spec.input, spec.crop);
    if (!spec.weights_dir.empty())
        spec.params = weights::load_dory_params(net::build_network(spec.variant), spec.weights_dir);
}

} // namespace

run::RunSpec prepare_network_run(const NetworkRequest& request) {
    run::RunSpec spec = make_spec(request);
    // The checks before the run (run_checks.h), then the files the run reads; the trace's checks come
    // after these (preflight_traces), so that a refused input creates no folder.
    check_network_fits(spec, request.choices.l1_budget_origin);
    read_family_inputs(spec);
    return spec;
}

bool has_trace(const run::NetworkRunResult& result) { return result.network_ended; }

nlohmann::ordered_json network_run_json(const run::NetworkRunResult& result, const run::RunSpec& spec,
                                        const ReportOptions& options,
                                        const std::optional<std::string>& trace_dir) {
    nlohmann::ordered_json json = network_report_json(result, options);
    if (trace_dir && has_trace(result)) {
        json["trace"]["sample_rate_Sps"] = spec.sample_rate_Hz;
        json["trace"]["samples"] = result.power_series.samples();
        json["trace"]["files"] = {"power.rld", "power.csv", "power_tidy.csv", "power.svg", "report.json"};
    }
    return json;
}

ReportOptions report_options(const run::RunSpec& spec, const run::NetworkRunResult& result, int status,
                             const std::optional<std::string>& trace_dir) {
    ReportOptions report;
    report.check = spec.check;
    report.synthetic_params = spec.weights_dir.empty() && !spec.model;
    report.expected_dir = spec.expected_dir;
    report.status = status;
    report.trace_dir = trace_dir;
    report.trace_written = trace_dir && has_trace(result);
    return report;
}

trace::StagedFiles stage_network_traces(const std::string& dir, const run::NetworkRunResult& result,
                                        const nlohmann::ordered_json& report_json) {
    trace::PowerSeries series = result.power_series;
    series.label = network_label(result.net);
    return trace::stage_run_traces(dir, series, report_json.dump(2) + "\n",
                                   fmt::format("{}: power of the two domains", series.label));
}

power::PowerSumPoint power_sum_point(const Gap8Params& p) {
    return {.fc_vdd_v = p.clocks.fc_vdd_v,
            .cl_vdd_v = p.clocks.cl_vdd_v,
            .fc_mhz = p.clocks.fc_mhz,
            .cl_mhz = p.clocks.cl_mhz,
            .cluster_cores = 8,
            .tcdm_banks = int(p.cluster.tcdm_banks)};
}

std::string network_label(const net::Network& n) {
    if (!n.family) return n.id;
    return fmt::format("{} γ{} {}", net::block_name(n.variant.block), n.variant.gamma,
                       n.variant.bypass ? "by-pass" : "no by-pass");
}

} // namespace gap8::session
