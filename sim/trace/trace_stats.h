#pragma once
// Summary of a trace for `gap8sim trace info`: per-channel min/mean/max in SI units, per domain the merged
// current, the power and the energy, and per layer (from DI1) and per frame (DI2) the energy and the
// average power, with the mean and standard deviation of each layer over the frames.
#include <optional>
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

/// One interval (a layer or a frame): its samples, and its energy per energy_names (none when unknown).
struct IntervalStats {
    std::string name;
    uint64_t first_sample = 0, end_sample = 0;
    int frame = -1; ///< the frame (DI2 interval) it lies in, or -1
    double start_s = 0, duration_s = 0;
    std::vector<double> energy_J; ///< per TraceStats::energy_names; empty when the trace has no power
    /// Average power per energy name (energy / duration), empty for an interval without a sample.
    std::vector<double> power_W() const;
};

/// A layer name over every frame it appears in: mean and standard deviation (n - 1) of its values.
struct LayerSummary {
    std::string name;
    size_t count = 0;
    double mean_duration_s = 0, sd_duration_s = 0;
    std::vector<double> mean_energy_J, sd_energy_J; ///< per energy name
    std::vector<double> mean_power_W;               ///< mean energy / mean duration
};

struct TraceStats {
    uint64_t samples = 0;
    double duration_s = 0;
    std::vector<SeriesStats> channels; ///< in table order
    std::vector<SeriesStats> derived;  ///< merged currents, powers, total power
    std::vector<double> energy_J;      ///< per domain with power, then the total (when any)
    std::vector<std::string> energy_names;
    std::vector<Marker> markers;
    std::string convention;             ///< "level" or "toggle": how the markers were read
    std::vector<IntervalStats> layers;  ///< one per marker, in order
    std::vector<IntervalStats> frames;  ///< the DI2-high intervals (empty: none)
    std::vector<LayerSummary> per_name; ///< by name, in the order of first appearance
};

/// Reads every row of `source` once (streaming). `markers`: the convention of a file whose comment states
/// none (--markers).
TraceStats compute_stats(RowSource& source, std::optional<MarkerConvention> markers = std::nullopt);

} // namespace gap8::trace
