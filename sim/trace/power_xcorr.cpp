#include "sim/trace/power_xcorr.h"

#include <algorithm>
#include <cmath>

namespace gap8::trace {

namespace {

constexpr double kCoarseBudget = 2e7; ///< sample products the exhaustive coarse search may cost
constexpr double kMinOverlap = 0.75;  ///< of the shorter trace

/// Pearson correlation of x and y (0 when either is constant).
double pearson(const std::vector<double>& x, const std::vector<double>& y) {
    size_t n = x.size();
    if (n < 2) return 0;
    double mx = 0, my = 0;
    for (size_t i = 0; i < n; ++i)
        mx += x[i], my += y[i];
    mx /= (double)n, my /= (double)n;
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i < n; ++i) {
        double a = x[i] - mx, b = y[i] - my;
        sxy += a * b, sxx += a * a, syy += b * b;
    }
    return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

/// Means of `p` over [t0 + k g, t0 + (k + 1) g) for k < n.
void resample(const PowerIntegral& p, double t0, double g, size_t n, std::vector<double>& out) {
    out.resize(n);
    for (size_t k = 0; k < n; ++k)
        out[k] = p.mean(t0 + (double)k * g, t0 + (double)(k + 1) * g);
}

} // namespace

XcorrResult xcorr_offset(const PowerIntegral& meas, const PowerIntegral& sim) {
    XcorrResult r;
    const double tm = meas.duration_s(), ts = sim.duration_s();
    const double coarse_native = std::max(meas.dt_s(), sim.dt_s()),
                 fine_native = std::min(meas.dt_s(), sim.dt_s());
    const double overlap = kMinOverlap * std::min(tm, ts);
    const double lo = overlap - ts, hi = tm - overlap; // offsets with enough overlap
    if (hi < lo || overlap <= 0) return r;

    // Coarse: both traces on one grid of step g (origin 0 in each), every integer lag.
    double g = std::max(coarse_native, std::sqrt((hi - lo) * overlap / kCoarseBudget));
    std::vector<double> mc, sc, x, y;
    resample(meas, 0, g, (size_t)(tm / g), mc);
    resample(sim, 0, g, (size_t)(ts / g), sc);
    long lag_lo = (long)std::ceil(lo / g), lag_hi = (long)std::floor(hi / g);
    double best = -2;
    long best_lag = 0;
    for (long lag = lag_lo; lag <= lag_hi; ++lag) {
        long a = std::max(0L, lag), b = std::min((long)mc.size(), lag + (long)sc.size());
        if (b - a < 2) continue;
        x.assign(mc.begin() + a, mc.begin() + b);
        y.assign(sc.begin() + (a - lag), sc.begin() + (b - lag));
        double c = pearson(x, y);
        ++r.evaluations, r.sample_pairs += (uint64_t)(b - a);
        if (c > best) best = c, best_lag = lag;
    }
    r.coarse_step_s = g;
    if (r.evaluations == 0) return r; // no lag overlaps two coarse steps: nothing was tried
    r.stages = 1;
    double offset = (double)best_lag * g, step = g;

    // Refinements: offsets d within two steps of the best, at 1/8 of the step, on the coarser trace's windows
    // (or the step, when it is longer), the other trace integrated exactly over the shifted windows.
    while (step > fine_native) {
        double next = std::max(step / 8, fine_native * 0.999);
        double grid = std::max(coarse_native, next);
        bool meas_grid = meas.dt_s() >= sim.dt_s();
        double center = offset, stage_best = -2;
        for (int k = -16; k <= 16; ++k) {
            double d = center + k * next;
            if (d < lo || d > hi) continue;
            // Overlap in measured time, its start on a sample boundary of the coarser trace.
            double a = std::max(0.0, d), b = std::min(tm, d + ts);
            double origin = meas_grid ? 0.0 : d; // measured time of the grid's origin
            double t0 = origin + std::ceil((a - origin) / grid - 1e-9) * grid;
            if (b - t0 < 2 * grid) continue;
            size_t n = (size_t)((b - t0) / grid + 1e-9);
            resample(meas, t0, grid, n, x);
            resample(sim, t0 - d, grid, n, y);
            double c = pearson(x, y);
            ++r.evaluations, r.sample_pairs += n;
            if (c > stage_best) stage_best = c, offset = d;
        }
        if (stage_best > -2) best = stage_best;
        step = next;
        ++r.stages;
    }
    r.offset_s = offset;
    r.correlation = best;
    r.final_step_s = step;
    return r;
}

} // namespace gap8::trace
