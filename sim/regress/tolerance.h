#pragma once
// How far each metric may move before a check fails: a percentage of the baseline value, per metric
// (`--tolerance METRIC=PCT`), over the defaults of metrics.h (cycles and bytes exact, energy 0.1 %).
#include <array>
#include <string>

#include "sim/regress/metrics.h"

namespace gap8::regress {

struct Tolerances {
    std::array<double, kMetricCount> pct; ///< per metric, % of the baseline value

    /// The defaults (Metric::default_tolerance_pct).
    Tolerances();
    /// Sets one from "METRIC=PCT" ("cluster_cycles=2", "energy_uJ=0.5%"): an unknown metric (with the
    /// nearest name), a missing '=', or a PCT that is not a number from 0 to 100 throws
    /// std::invalid_argument naming the text.
    void set(const std::string& assignment);
    /// Whether `now` is within the tolerance of `baseline` for `metric`: |now - baseline| <= baseline x
    /// pct / 100 (a baseline of 0 allows no move).
    bool within(std::size_t metric, double baseline, double now) const;
};

} // namespace gap8::regress
