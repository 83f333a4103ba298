#pragma once
// Summary of a trace for `gap8sim trace info`: per-channel min/mean/max in SI units, and per domain
// the merged current, the power and the energy.
#include <string>
#include <vector>

#include "sim/trace/power_channels.h"

namespace gap8::trace {

struct SeriesStats {
    std::string name; ///< channel name, or "fc_current" / "fc_power" / "total_power" for derived series
    std::string unit; ///< SI symbol ("V", "A", "W"), empty for binary and unit-less
    uint64_t count = 0;
    double min = 0, max = 0, sum = 0;
    double mean() const { return count ? sum / (double)count : 0.0; }
    void add(double v);
};

struct TraceStats {
    uint64_t samples = 0;
    double duration_s = 0;
    std::vector<SeriesStats> channels; ///< in table order
    std::vector<SeriesStats> derived;  ///< merged currents, powers, total power
    std::vector<double> energy_J;      ///< per domain with power, then the total (when any)
    std::vector<std::string> energy_names;
    std::vector<Marker> markers;
};

/// Reads every row of `source` once (streaming).
TraceStats compute_stats(RowSource& source);

} // namespace gap8::trace
