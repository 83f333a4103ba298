#pragma once
// An upper bound of each domain's power at an operating point, from the coefficients alone (before a
// run): what a run's power trace must be able to store (the logger's high range), checked up front.
#include "sim/power/power_params.h"

namespace gap8::power {

/// The clocks and supplies the bound is for.
struct PeakPoint {
    double fc_mhz = 0, cl_mhz = 0;
    double fc_vdd_v = 1.2, cl_vdd_v = 1.2;
    int cluster_cores = 8, tcdm_banks = 16;
};

struct PeakPower {
    double fc_W = 0, cl_W = 0;
};

/// Per cycle of each domain, every source at once at its costliest: each core retiring its costliest
/// instruction class with its running clock tree, every TCDM bank and FC TCDM port accessed, four L2
/// words, a line refill of each icache, the cluster DMA moving 8 B and the uDMA 4 B, every core woken,
/// the background; scaled as the model scales dynamic energy ((V/Vref)^2 x dynamic_scale), plus the
/// leakage at the supply. No run draws more, so a trace whose bound fits the logger's range cannot clip.
PeakPower peak_power_bound(const PowerParams& p, const PeakPoint& point);

} // namespace gap8::power
