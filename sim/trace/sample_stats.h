#pragma once
// Mean and sample standard deviation of a few values (per-layer figures over frames: trace info, trace
// compare).
#include <cmath>
#include <vector>

namespace gap8::trace {

inline double mean_of(const std::vector<double>& v) {
    double s = 0;
    for (double x : v)
        s += x;
    return v.empty() ? 0.0 : s / (double)v.size();
}

/// The sample standard deviation (n - 1); 0 for fewer than two values.
inline double sd_of(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    double m = mean_of(v), s = 0;
    for (double x : v)
        s += (x - m) * (x - m);
    return std::sqrt(s / (double)(v.size() - 1));
}

} // namespace gap8::trace
