// The power model's one calibration (configs/power/README.md "Calibration"): Tiny-PULP-Dronet gamma 0.125
// without by-pass, synthetic weights and image, planner tiles, 8 cores, at the energy-efficient operating
// point (configs/opp/energy-efficient.yaml), averages 34 mW over one inference for the two domains
// together, as measured on a GAP8 board. Only power.calibration.dynamic_scale is fitted:
//
//   power_calibration            prints the arithmetic and the dynamic_scale that reproduces 34 mW
//   power_calibration --check    exit 1 unless the built-in configuration gives 34 mW within 2 %
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <fmt/format.h>

#include "kernels/net/family.h"
#include "kernels/run/network_run.h"
#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "platform/gap8/opp_presets.h"
#include "sim/power/power_config.h"

using namespace gap8;

namespace {

constexpr double kMeasured_mW = 34.0;
constexpr double kTolerance = 0.02;

struct Inference {
    double seconds = 0;
    power::DomainEnergy energy;
    double fc_leakage_W = 0, cl_leakage_W = 0;
};

Inference simulate(double dynamic_scale) {
    config::Config cfg = default_config();
    apply_opp(cfg, "energy-efficient", "power_calibration");
    run::RunSpec spec;
    spec.variant = {net::Block::ResBlock, 0.125, false};
    spec.platform = load_params(cfg);
    spec.power.dynamic_scale = dynamic_scale;
    const run::NetworkRunResult r = run::run_network(spec);
    if (!r.network_ended) throw std::runtime_error("the calibration run ended before the network did");
    const run::FrameResult& f = r.frames.front();
    return {static_cast<double>(f.end_ps - f.start_ps) * 1e-12, f.energy, r.fc_leakage_W, r.cl_leakage_W};
}

double mw(double joules, double seconds) { return joules / seconds * 1e3; }

} // namespace

int main(int argc, char** argv) {
    const bool check = argc > 1 && std::strcmp(argv[1], "--check") == 0;
    const double scale = power::default_power_params().dynamic_scale;
    if (check) {
        const Inference i = simulate(scale);
        const double p = mw(i.energy.total_J(), i.seconds);
        const double err = (p - kMeasured_mW) / kMeasured_mW;
        fmt::print(
            "calibration point: {:.3f} mW average (FC/SoC {:.3f} + cluster {:.3f}) with dynamic_scale {}; "
            "measured {} mW; {:+.2f} % (tolerance {} %)\n",
            p, mw(i.energy.fc_J, i.seconds), mw(i.energy.cl_J, i.seconds), scale, kMeasured_mW, err * 100,
            kTolerance * 100);
        return std::fabs(err) <= kTolerance ? 0 : 1;
    }
    // The model is linear in dynamic_scale: E = E_leak + k x E_dyn(1). Leakage does not scale.
    const Inference one = simulate(1.0);
    const double t = one.seconds;
    const double leak_J = (one.fc_leakage_W + one.cl_leakage_W) * t; // the cluster is powered all inference
    const double dyn_J = one.energy.total_J() - leak_J;
    const double target_J = kMeasured_mW * 1e-3 * t;
    const double k = (target_J - leak_J) / dyn_J;
    fmt::print("inference: {:.6f} ms at FC 50 / cluster 100 MHz, 1.0 V\n", t * 1e3);
    fmt::print("with dynamic_scale 1: FC/SoC {:.4f} mW + cluster {:.4f} mW = {:.4f} mW ({:.4f} uJ)\n",
               mw(one.energy.fc_J, t), mw(one.energy.cl_J, t), mw(one.energy.total_J(), t),
               one.energy.total_J() * 1e6);
    fmt::print(
        "  leakage: FC/SoC {:.4f} mW + cluster {:.4f} mW = {:.4f} mW ({:.4f} uJ); dynamic {:.4f} mW ({:.4f} "
        "uJ)\n",
        one.fc_leakage_W * 1e3, one.cl_leakage_W * 1e3, (one.fc_leakage_W + one.cl_leakage_W) * 1e3,
        leak_J * 1e6, mw(dyn_J, t), dyn_J * 1e6);
    fmt::print("measured {} mW over {:.6f} ms = {:.4f} uJ\n", kMeasured_mW, t * 1e3, target_J * 1e6);
    fmt::print("dynamic_scale = ({:.4f} - {:.4f}) / {:.4f} = {:.4f}\n", target_J * 1e6, leak_J * 1e6,
               dyn_J * 1e6, k);
    const Inference fitted = simulate(k);
    fmt::print(
        "with dynamic_scale {:.4f}: FC/SoC {:.4f} mW + cluster {:.4f} mW = {:.4f} mW (FC/SoC {:.1f} %)\n", k,
        mw(fitted.energy.fc_J, fitted.seconds), mw(fitted.energy.cl_J, fitted.seconds),
        mw(fitted.energy.total_J(), fitted.seconds), 100 * fitted.energy.fc_J / fitted.energy.total_J());
    fmt::print("built-in dynamic_scale: {}\n", scale);
    return 0;
}
