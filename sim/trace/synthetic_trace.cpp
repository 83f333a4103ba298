#include "sim/trace/synthetic_trace.h"

#include <algorithm>
#include <cmath>

#include "sim/trace/rld_format.h"

namespace gap8::trace {

void encode_current(double current_A, int64_t& low, int64_t& high, int64_t& valid) {
    valid = std::fabs(current_A) < kLowRangeLimit_A;
    double clamped = std::clamp(current_A, -kLowRangeLimit_A, kLowRangeLimit_A);
    low = std::llround(clamped * 1e11);
    high = std::llround(current_A * 1e9);
}

Trace synthetic_trace(const SyntheticSpec& spec) {
    Trace t;
    t.info.file_version = spec.file_version;
    t.info.sample_rate_Hz = spec.sample_rate_Hz;
    t.info.block_size = spec.block_size;
    t.info.channels = sim_channels(spec.file_version);
    t.info.mac = {0x02, 0x00, 0x00, 0x00, 0x8a, 0x08}; // locally administered: not a real logger
    t.info.start_sec = 1767225600;                     // 2026-01-01T00:00:00Z, fixed for determinism
    std::string names;
    for (const std::string& n : spec.layers)
        names += (names.empty() ? "" : ",") + n;
    t.info.comment = "gap8sim synthetic trace; layers=" + names;

    const TraceInfo& info = t.info;
    int v1 = info.find("V1"), v2 = info.find("V2"), di1 = info.find("DI1");
    int i1l = info.find("I1L"), i1h = info.find("I1H"), i2l = info.find("I2L"), i2h = info.find("I2H");
    int ok1 = info.find("I1L_valid"), ok2 = info.find("I2L_valid");
    size_t nl = spec.layers.size();
    // Layers share the middle 80 % of the run; a 20 % gap between them keeps DI1 edges apart.
    uint64_t lead = spec.samples / 10, span = nl ? (spec.samples * 8 / 10) / nl : 0;
    uint32_t lcg = 12345;
    std::vector<int64_t> row(info.channels.size());
    for (uint64_t s = 0; s < spec.samples; ++s) {
        lcg = lcg * 1664525u + 1013904223u;
        double noise = ((lcg >> 8) / double(1 << 24) - 0.5) * 0.02;
        int layer = -1;
        if (span && s >= lead && s < lead + span * nl && (s - lead) % span < span * 8 / 10)
            layer = int((s - lead) / span);
        double fc_A = 1.5e-3 * (1 + noise) + (layer >= 0 ? 2.5e-3 : 0);           // FC: idle 1.5 mA
        double cl_A = layer >= 0 ? (18e-3 + 8e-3 * layer) * (1 + noise) : 0.4e-3; // cluster: gated when idle
        std::fill(row.begin(), row.end(), 0);
        row[di1] = layer >= 0;
        row[v1] = row[v2] = std::llround(spec.vdd_V * 1e8);
        encode_current(fc_A, row[i1l], row[i1h], row[ok1]);
        encode_current(cl_A, row[i2l], row[i2h], row[ok2]);
        t.values.insert(t.values.end(), row.begin(), row.end());
    }
    return t;
}

} // namespace gap8::trace
