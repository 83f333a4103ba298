#pragma once
// `gap8sim trace compare`: a measured power trace against a simulated one. The two are aligned on their DI1
// edges (the simulated trace's layer boundaries), or by cross-correlation of the total power when the
// measurement has no DI1 edges; then the gain (measured / simulated energy over the aligned span) and, per
// layer of the simulated trace, duration and energy of each and their differences (traces/README.md). A
// measurement of several inferences (DI2 frames) against a simulation of fewer is compared frame by frame.
#include <optional>
#include <string>
#include <vector>

#include "sim/trace/power_channels.h"
#include "sim/trace/power_xcorr.h"

namespace gap8::trace {

/// A simulated DI1 edge that has no partner in the measured trace.
struct MissingEdge {
    size_t edge = 0;                 ///< index among the simulated trace's edges
    size_t frame = 0;                ///< the comparison (measured frame group) it is missing in
    double sim_time_s = 0;           ///< where it is in the simulated trace
    double expected_meas_time_s = 0; ///< where it should be in the measured one (sim time + offset)
    int ends = -1, starts = -1;      ///< the simulated layers it ends and starts, or -1
    std::string ends_name, starts_name;
};

/// A simulated layer that the comparison cannot resolve, and so does not report.
struct UnresolvedLayer {
    size_t layer = 0;
    std::string name;
    std::string reason; ///< "shorter than one sample of X (spacing ... ms)"
};

/// One measured value of a row in one comparison (measured frame group).
struct FrameValue {
    size_t frame = 0;
    double meas_start_s = 0, meas_duration_s = 0, meas_energy_J = 0;
};

/// One row of the per-layer table: a simulated layer, or several merged where an edge between them is
/// missing or not shown. With several comparisons the measured values are their means.
struct LayerComparison {
    std::string name;               ///< the layer's name; merged layers "a+b"
    std::vector<size_t> sim_layers; ///< indices of the simulated layers it covers
    double sim_start_s = 0, meas_start_s = 0;
    double sim_duration_s = 0;
    std::optional<double>
        meas_duration_s; ///< none when aligned by cross-correlation (it is the simulated one)
    double sim_energy_J = 0, meas_energy_J = 0;
    std::vector<double> sim_domain_J, meas_domain_J; ///< per common domain
    /// With several comparisons: the standard deviations of the measured values, and each one.
    std::optional<double> meas_duration_sd_s, meas_energy_sd_J;
    std::vector<FrameValue> frames;
};

/// One comparison of the simulated trace with a group of measured frames (or the whole measured trace).
struct FrameComparison {
    size_t frame = 0;    ///< index; its measured frames are frame x sim_frames ...
    double offset_s = 0; ///< measured time of simulated time 0 for this group
    double gain = 0;     ///< measured / simulated energy over its span
    double meas_span_start_s = 0, meas_span_end_s = 0;
    size_t paired_edges = 0, missing_edges = 0;
};

/// (b - a) / a in %, or none when a is 0.
std::optional<double> diff_pct(double a, double b);

struct CompareOptions {
    /// The convention of a trace whose comment states none (--markers); default: the simulated trace's for
    /// the measured one, level for the simulated one (toggle when its layers touch).
    std::optional<MarkerConvention> markers;
};

struct CompareResult {
    std::string method;                    ///< "di1" or "xcorr"
    bool power = true;                     ///< energies in J (V x I); false: charge in C (current only)
    std::vector<std::string> domains;      ///< common domains: "fc", "cl"
    std::string sim_markers, meas_markers; ///< the conventions used: "toggle" or "level"
    double offset_s = 0;                   ///< measured time of simulated time 0 (the first comparison's)
    std::string offset_estimate;           ///< "edge-windows", "median" or "xcorr"
    double gain = 0;                       ///< measured / simulated energy over the spans (all comparisons)
    std::vector<double> domain_gain;       ///< per common domain
    double sim_span_start_s = 0, sim_span_end_s = 0, meas_span_start_s = 0, meas_span_end_s = 0;
    double sim_span_J = 0, meas_span_J = 0; ///< of the first comparison
    /// Mean power over the spans, measured / simulated: the gain without the difference in duration.
    double power_ratio = 0;
    size_t sim_edges = 0, meas_edges = 0, matched_edges = 0, extra_edges = 0;
    size_t sim_frames = 0, meas_frames = 0;   ///< DI2 frames of each (0: none marked)
    std::vector<FrameComparison> comparisons; ///< one per group of measured frames compared (at least one)
    std::vector<MissingEdge> missing_edges;
    std::vector<UnresolvedLayer> unresolved;
    std::vector<LayerComparison> layers;
    LayerComparison totals;            ///< sums of the rows
    std::vector<std::string> notes;    ///< merged and left-out layers, what the alignment could not do
    std::vector<std::string> warnings; ///< what makes the comparison implausible (unrelated traces)
    std::optional<XcorrResult> xcorr;
};

/// Compares `measured` with `simulated`; `simulated.markers` (or its DI1) defines the layers and the DI1
/// convention. The names are the files' in messages. Throws TraceError: no common domain, layers that do not
/// match (more missing edges than a dropped edge explains), nothing to align, traces too short to align.
CompareResult compare_traces(const Trace& measured, const Trace& simulated, const std::string& measured_name,
                             const std::string& simulated_name, const CompareOptions& options = {});

/// The gain beyond which a comparison is implausible (the factor either way); the smallest cross-correlation
/// that shows a common structure: kPlausibleCorrelation, and kChanceMargin x what noise reaches as the best
/// of the offsets tried (sqrt(2 ln offsets / windows)); supplies further apart than kSupplyTolerance warn.
inline constexpr double kPlausibleGainFactor = 2.0;
inline constexpr double kPlausibleCorrelation = 0.5;
inline constexpr double kChanceMargin = 1.5;
inline constexpr double kSupplyTolerance = 0.05;

} // namespace gap8::trace
