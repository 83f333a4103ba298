#include "kernels/run/trace_preflight_inputs.h"

#include "kernels/net/family.h"
#include "sim/power/power_peak.h"

namespace gap8::run {

trace::TracePreflightInputs trace_preflight_inputs(const RunSpec& spec, const std::string& dir) {
    const ClockParams& clk = spec.platform.clocks;
    const power::PeakPower peak = power::peak_power_bound(
        spec.power, {.fc_mhz = clk.fc_mhz,
                     .cl_mhz = clk.cl_mhz,
                     .fc_vdd_v = clk.fc_vdd_v,
                     .cl_vdd_v = clk.cl_vdd_v,
                     .cluster_cores = 8, // as power_point(): GAP8's eight cores all leak and clock
                     .tcdm_banks = int(spec.platform.cluster.tcdm_banks)});
    const net::Network net = spec.model ? spec.model->net : net::build_network(spec.variant);
    const double cores = spec.platform.cluster.cores ? spec.platform.cluster.cores : 8;
    const double cycles = double(spec.frames) * double(net.total_macs()) / (kPeakMacsPerCoreCycle * cores);
    trace::TracePreflightInputs in;
    in.dir = dir;
    in.sample_rate_Hz = spec.sample_rate_Hz;
    in.min_simulated_s = clk.cl_mhz > 0 ? cycles / (clk.cl_mhz * 1e6) : 0;
    in.fc_peak_A = clk.fc_vdd_v > 0 ? peak.fc_W / clk.fc_vdd_v : 0;
    in.cl_peak_A = clk.cl_vdd_v > 0 ? peak.cl_W / clk.cl_vdd_v : 0;
    return in;
}

} // namespace gap8::run
