#pragma once
// A PowerSeries shaped like one γ 0.125 Tiny-PULP-Dronet inference: 9 layers of very unequal widths (the
// first 76 % of the time), the FC in the low current range when idle, the cluster in the high range while
// it computes, DI1 toggling at each of the 10 layer boundaries and DI2 high during the inference.
#include <cmath>

#include "sim/trace/power_trace.h"
#include "sim/tracing/power_series.h"

namespace gap8::test {

inline trace::PowerSeries nine_layer_series(uint32_t rate_Hz = 64000, size_t samples = 2500) {
    trace::PowerSeries s;
    s.sample_rate_Hz = rate_Hz;
    s.fc_vdd_V = 1.0, s.cl_vdd_V = 1.0, s.fc_mhz = 50, s.cl_mhz = 100;
    s.label = "resblock \u03b30.125 no by-pass";
    s.layer_names = {"first_conv", "pool",     "B1.conv1", "B1.conv2", "B2.conv1",
                     "B2.conv2",   "B3.conv1", "B3.conv2", "fc"};
    const double share[] = {0.76, 0.06, 0.05, 0.035, 0.03, 0.025, 0.02, 0.012, 0.008}; // of the layers' time
    trace::TraceInfo info;
    info.sample_rate_Hz = rate_Hz;
    double dt = info.sample_period_s();
    size_t idle = samples / 25, busy = samples - 2 * idle, at = idle;
    for (size_t k = 0; k < 9; ++k) {
        size_t width = k == 8 ? idle + busy - at : (size_t)std::llround(share[k] * (double)busy);
        s.layers.push_back({s.layer_names[k], at, at + width});
        at += width;
    }
    s.fc_J.resize(samples), s.cl_J.resize(samples), s.di1.resize(samples), s.di2.resize(samples);
    uint32_t lcg = 7;
    for (size_t k = 0; k < samples; ++k) {
        lcg = lcg * 1664525u + 1013904223u;
        double noise = ((lcg >> 8) / double(1 << 24) - 0.5) * 0.04;
        int layer = -1, edges = 0;
        for (size_t i = 0; i < s.layers.size(); ++i) {
            if (k >= s.layers[i].first_sample) ++edges;
            if (k >= s.layers[i].first_sample && k < s.layers[i].end_sample) layer = (int)i;
        }
        if (k >= s.layers.back().end_sample) ++edges;          // the boundary after the last layer
        double fc_W = layer < 0 ? 1.4e-3 : 6e-3 * (1 + noise); // 1.4 mA idle: low range
        double cl_W = layer < 0 ? 0.0 : (24e-3 + 1.5e-3 * (layer % 4)) * (1 + noise); // high range
        s.fc_J[k] = fc_W * dt;
        s.cl_J[k] = cl_W * dt;
        s.di1[k] = edges % 2;
        s.di2[k] = layer >= 0;
    }
    return s;
}

} // namespace gap8::test
