#include "tests/support/run_like_trace.h"

#include <algorithm>
#include <cmath>

#include "sim/trace/power_channels.h"
#include "sim/trace/rld_format.h"
#include "sim/trace/synthetic_trace.h"

namespace gap8::test {

namespace {

struct Segment {
    double t0, t1, fc_W, cl_W; ///< model time (s)
};

double frame_s(const RunLikeSpec& s) {
    double sum = 0;
    for (double ms : s.layer_ms)
        sum += ms * 1e-3;
    return sum;
}

double frame_start_s(const RunLikeSpec& s, int f) {
    return s.lead_ms * 1e-3 + f * (frame_s(s) + s.gap_ms * 1e-3);
}

std::vector<Segment> segments(const RunLikeSpec& s) {
    std::vector<Segment> out;
    double idle_fc = s.idle_fc_mW * 1e-3, idle_cl = s.idle_cl_mW * 1e-3;
    double t = -s.offset_ms * 1e-3;
    for (int f = 0; f < s.frames; ++f) {
        double start = frame_start_s(s, f);
        out.push_back({t, start, idle_fc, idle_cl});
        t = start;
        for (size_t l = 0; l < s.layer_ms.size(); ++l) {
            double end = t + s.layer_ms[l] * 1e-3;
            out.push_back({t, end, s.fc_mW[l] * 1e-3, s.cl_mW[l] * 1e-3});
            t = end;
        }
    }
    out.push_back({t, t + s.tail_ms * 1e-3, idle_fc, idle_cl});
    return out;
}

} // namespace

std::vector<double> run_like_edges_s(const RunLikeSpec& s) {
    std::vector<double> edges;
    for (int f = 0; f < s.frames; ++f) {
        double t = frame_start_s(s, f);
        edges.push_back(t);
        for (double ms : s.layer_ms)
            edges.push_back(t += ms * 1e-3);
    }
    return edges;
}

trace::Trace run_like_trace(const RunLikeSpec& s) {
    trace::Trace t;
    t.info.sample_rate_Hz = s.rate_Hz;
    t.info.block_size = s.rate_Hz;
    t.info.channels = trace::sim_channels(4);
    t.info.start_sec = 1767225600;
    double dt = t.info.sample_period_s(), origin = -s.offset_ms * 1e-3;
    std::vector<double> edges = run_like_edges_s(s);
    if (s.comment) {
        std::string names;
        for (const auto& n : s.names)
            names += (names.empty() ? "" : ",") + n;
        // The layers in samples (an edge at t shows first in the sample at or after it), for the groups.
        std::vector<trace::Marker> layers;
        size_t per = s.layer_ms.size() + 1;
        auto sample = [&](double e) { return (uint64_t)std::ceil((e - origin) / dt - 1e-9); };
        for (size_t e = 0; e + 1 < edges.size(); ++e)
            if (e % per != per - 1)
                layers.push_back({s.names[e % per], sample(edges[e]), sample(edges[e + 1])});
        std::string groups = s.level ? "" : trace::edge_groups_field(layers, s.layer_ms.size());
        t.info.comment = "gap8sim run; test model; layers=" + names +
                         (s.level ? ";markers=level" : ";markers=toggle") +
                         (groups.empty() ? "" : "," + groups);
    }
    const trace::TraceInfo& info = t.info;
    int v1 = info.find("V1"), v2 = info.find("V2"), di1 = info.find("DI1"), di2 = info.find("DI2");
    int i1l = info.find("I1L"), i1h = info.find("I1H"), i2l = info.find("I2L"), i2h = info.find("I2H");
    int ok1 = info.find("I1L_valid"), ok2 = info.find("I2L_valid");

    std::vector<Segment> segs = segments(s);
    std::vector<double> toggles;
    for (size_t e = 0; e < edges.size(); ++e)
        if (std::find(s.drop_edges.begin(), s.drop_edges.end(), e) == s.drop_edges.end())
            toggles.push_back(edges[e]);
    size_t per_frame = s.layer_ms.size() + 1;

    size_t n = (size_t)std::floor((segs.back().t1 - origin) / dt);
    uint32_t lcg = 2463534242u;
    auto uniform = [&] {
        lcg = lcg * 1664525u + 1013904223u;
        return (lcg >> 8) / double(1 << 23) - 1.0;
    };
    std::vector<int64_t> row(info.channels.size());
    size_t seg = 0;
    for (size_t k = 0; k < n; ++k) {
        double a = origin + k * dt, b = a + dt; // the window in model time
        double fc_J = 0, cl_J = 0;
        while (seg + 1 < segs.size() && segs[seg].t1 <= a)
            ++seg;
        for (size_t i = seg; i < segs.size() && segs[i].t0 < b; ++i) {
            double len = std::min(b, segs[i].t1) - std::max(a, segs[i].t0);
            if (len > 0) fc_J += segs[i].fc_W * len, cl_J += segs[i].cl_W * len;
        }
        // Levels at the window's start: toggles at or before it.
        size_t count = (size_t)(std::upper_bound(toggles.begin(), toggles.end(), a) - toggles.begin());
        bool frame = false;
        for (int f = 0; f < s.frames; ++f)
            frame = frame ||
                    (a >= edges[f * per_frame] - 0.2e-3 && a < edges[f * per_frame + per_frame - 1] + 0.1e-3);
        std::fill(row.begin(), row.end(), 0);
        row[di1] = s.layer_pad && count % 2;
        if (s.level) {
            // High from each layer's start (plus the gap, but the first) to its end.
            bool high = false;
            for (size_t e = 0; e + 1 < edges.size(); ++e) {
                if (e % per_frame == per_frame - 1) continue; // between frames
                double from = edges[e] + (e % per_frame ? s.level_gap_ms * 1e-3 : 0.0);
                high = high || (a >= from && a < edges[e + 1]);
            }
            row[di1] = s.layer_pad && high;
        }
        row[di2] = s.frame_pad && frame;
        row[v1] = std::llround(s.fc_vdd_V * 1e8);
        row[v2] = std::llround(s.cl_vdd_V * 1e8);
        double fc_A = fc_J / (s.fc_vdd_V * dt) * s.gain * (1 + s.noise * uniform());
        double cl_A = cl_J / (s.cl_vdd_V * dt) * s.gain * (1 + s.noise * uniform());
        trace::encode_current(fc_A, row[i1l], row[i1h], row[ok1]);
        trace::encode_current(cl_A, row[i2l], row[i2h], row[ok2]);
        t.values.insert(t.values.end(), row.begin(), row.end());
    }
    return t;
}

} // namespace gap8::test
