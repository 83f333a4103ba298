#pragma once
// The power model's configuration: configs/power/gap8.yaml built in, checked against the declared keys
// (path, type, range), with the same overlays as the platform (a file, `-p power.KEY=VALUE`).
#include <span>
#include <string>
#include <vector>

#include "sim/config/config.h"
#include "sim/power/power_params.h"

namespace gap8::power {

/// The name errors and dumps give the built-in power configuration.
inline constexpr const char* k_default_power_source = "<built-in configs/power/gap8.yaml>";

/// Every key of the power configuration (all under `power.`), in the file's order.
std::span<const config::Param> power_schema();
/// configs/power/gap8.yaml (embedded at build time), parsed and validated once per process; each call
/// returns a copy.
config::Config default_power_config();
/// load_power_params(default_power_config()), read once.
const PowerParams& default_power_params();
/// The values of a validated power configuration.
PowerParams load_power_params(const config::Config& cfg);

/// Where power_sum_warnings() adds the keys up: the run's supplies and clocks, the cores and banks that leak.
struct PowerSumPoint {
    double fc_vdd_v = 1.2, cl_vdd_v = 1.2;
    double fc_mhz = 250, cl_mhz = 175;
    int cluster_cores = 8, tcdm_banks = 16;
};
/// GAP8's vendor peak: 22.65 GOPS at 4.24 mW/GOP, about 96 mW (gap8.md, [GWT-gap]).
inline constexpr double k_vendor_peak_mW = 22.65 * 4.24;
/// Keys that add up to more than this (100 x the vendor peak, ~9.6 W) describe no GAP8.
inline constexpr double k_power_sum_warn_mW = 100 * k_vendor_peak_mW;
/// The power the keys add up to at `at`, mW: every leakage at its supply (as the model scales it) plus, per
/// cycle of each domain, the dearest instruction and clock state of every core, the dearer of each memory's
/// read and write, one icache refill, one DMA / uDMA byte, a wake-up per cluster core and the background;
/// the dynamic part times dynamic_scale x (vdd / reference_vdd_v)^2, as the model scales it.
struct PowerSum {
    double fc_leakage_mW = 0, fc_dynamic_mW = 0, cl_leakage_mW = 0, cl_dynamic_mW = 0;
    double total_mW() const { return fc_leakage_mW + fc_dynamic_mW + cl_leakage_mW + cl_dynamic_mW; }
};
PowerSum power_sum(const PowerParams& p, const PowerSumPoint& at);
/// One warning if the keys, each in its range, add up to more than k_power_sum_warn_mW at `at` (the CLI
/// prints it through cli::warn()); none otherwise.
std::vector<std::string> power_sum_warnings(const PowerParams& p, const PowerSumPoint& at);

} // namespace gap8::power
