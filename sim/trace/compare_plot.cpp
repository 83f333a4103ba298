#include "sim/trace/compare_plot.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "sim/trace/power_channels.h"

namespace gap8::trace {

namespace {

/// Rows [first, end) of `t` (clamped), with `markers` moved with them.
Trace slice(const Trace& t, int64_t first, int64_t end, const std::vector<Marker>& markers) {
    Trace out;
    out.info = t.info;
    int64_t n = (int64_t)t.rows();
    first = std::clamp<int64_t>(first, 0, n), end = std::clamp<int64_t>(end, first, n);
    size_t w = t.info.channels.size();
    out.values.assign(t.values.begin() + first * (int64_t)w, t.values.begin() + end * (int64_t)w);
    for (Marker m : markers) {
        if ((int64_t)m.end_sample <= first || (int64_t)m.first_sample >= end) continue;
        m.first_sample = (uint64_t)std::max<int64_t>((int64_t)m.first_sample - first, 0);
        m.end_sample = (uint64_t)std::min<int64_t>((int64_t)m.end_sample, end) - (uint64_t)first;
        out.markers.push_back(m);
    }
    return out;
}

} // namespace

std::map<std::string, std::string> compare_key_notes(const CompareResult& r) {
    struct Sum {
        double sim_s = 0, meas_s = 0;
        int rows = 0;
        bool measured = true;
    };
    std::map<std::string, Sum> sums;
    std::vector<std::string> order;
    for (const LayerComparison& row : r.layers) {
        auto [it, fresh] = sums.emplace(row.name, Sum{});
        Sum& s = it->second;
        s.sim_s += row.sim_duration_s, s.rows += 1;
        if (row.meas_duration_s)
            s.meas_s += *row.meas_duration_s;
        else
            s.measured = false;
    }
    std::map<std::string, std::string> notes;
    for (const auto& [name, s] : sums) {
        double sim_ms = s.sim_s / s.rows * 1e3, meas_ms = s.meas_s / s.rows * 1e3;
        std::string text = fmt::format("sim {:.4g} ms", sim_ms);
        if (s.measured) {
            text += fmt::format(", meas {:.4g} ms", meas_ms);
            if (sim_ms > 0) text += fmt::format(" ({:+.1f} %)", (meas_ms - sim_ms) / sim_ms * 100);
        }
        if (s.rows > 1) text += fmt::format(" \u00d7{}", s.rows);
        notes.emplace(name, text);
    }
    return notes;
}

std::string compare_overlay_svg(const Trace& measured, const Trace& simulated, const CompareResult& r,
                                const PlotOptions& options) {
    double dt_s = simulated.info.sample_period_s(), dt_m = measured.info.sample_period_s();
    // Simulated time t is measured time t + offset; the plot starts where both have samples.
    double t0 = std::max(0.0, -r.offset_s);
    double t1 = std::max((double)simulated.rows() * dt_s, r.meas_span_end_s - r.offset_s);
    Trace sim = slice(simulated, std::llround(t0 / dt_s), std::llround(t1 / dt_s), markers_of(simulated));
    Trace meas =
        slice(measured, std::llround((t0 + r.offset_s) / dt_m), std::llround((t1 + r.offset_s) / dt_m), {});
    // The layers are the simulated trace's: without them, no bands from the measured DI1 either.
    if (int di1 = meas.info.find("DI1"); di1 >= 0)
        for (size_t row = 0; row < meas.rows(); ++row)
            meas.values[row * meas.info.channels.size() + (size_t)di1] = 0;
    PlotOptions o = options;
    if (o.key_notes.empty()) o.key_notes = compare_key_notes(r);
    return plot_svg(sim, &meas, o);
}

} // namespace gap8::trace
