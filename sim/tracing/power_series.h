#pragma once
// A simulated power waveform as the power sampler produces it: the exact energy of each domain in each
// sample window, the layer GPIO levels and the layers, at one operating point. run_traces.h turns it into
// a Trace in the logger's channel set (I = E / (V x spacing) per domain) and writes the run's files.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

struct PowerSeries {
    uint32_t sample_rate_Hz = 64000; ///< nominal rate; window k is [k, k+1) x TraceInfo::sample_period_ps()
    double fc_vdd_V = 1.2, cl_vdd_V = 1.2; ///< supply of the SoC/FC domain (channel 1) and the cluster (2)
    double fc_mhz = 0, cl_mhz = 0;         ///< the operating point's clocks (title, comment)
    std::vector<double> fc_J, cl_J;        ///< energy of each window, per domain (same length)
    std::vector<uint8_t> di1,
        di2; ///< layer pad (toggles at each boundary), frame pad: level at each window's end
    std::vector<Marker> layers;           ///< every layer of every inference, in samples, in time order
    std::vector<std::string> layer_names; ///< the N names of one inference (the comment's layers=)
    uint64_t run_end_ps = 0; ///< the run's end: the last window is [(N-1) x spacing, this); 0 = unknown
    std::string label;       ///< what ran, e.g. "resblock γ0.125 no by-pass" (title, comment)
    size_t samples() const { return fc_J.size(); }
};

} // namespace gap8::trace
