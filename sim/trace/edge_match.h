#pragma once
// The DI1 edges of two traces and their pairing for `trace compare`: the simulated trace's layer boundaries
// against the measured trace's edges, in order, tolerating edges the measurement dropped (a short layer
// inside one sample, a glitch) and extra ones.
#include <cstdint>
#include <vector>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

/// True when the trace has a DI2 channel that is 1 in some sample (it marks frames).
bool has_frames(const Trace& trace);
/// The DI2-high intervals [first, end) in samples (the frames), in order.
std::vector<std::pair<uint64_t, uint64_t>> frame_intervals(const Trace& trace);

/// The DI1 edges as sample indices: k where DI1 differs between samples k - 1 and k, DI1 counted as 0 before
/// sample 0 (as MarkerTracker reads it: a trace whose DI1 is already high in sample 0 has an edge at 0).
/// With `frames`, only edges inside a DI2-high interval (DI2 1 at k or k - 1), as the toggle convention
/// counts them.
std::vector<uint64_t> di1_edges(const Trace& trace, bool frames);

/// One boundary of the measured trace: where its DI1 shows it, and the time window that holds it.
struct MeasuredEdge {
    uint64_t sample = 0;   ///< the first sample that shows it
    double lo_s = 0;       ///< earliest time it can have happened (-inf: before the recording, unknown)
    double hi_s = 0;       ///< latest
    double at_s = 0;       ///< the time the pairing uses
    uint64_t gap_from = 0; ///< level convention: the falling edge of a short low interval merged into it
    bool merged = false;
};

/// The measured boundaries. Toggle (or a level trace against level layers): every DI1 edge, held in the
/// window of the sample before it. Level against touching layers (`merge_low_gaps`): a low interval of at
/// most kLevelGapSamples samples between two high ones is one boundary (the falling and the rising edge
/// merged: the window spans both). An edge at sample 0 of a trace that does not start at reset
/// (`starts_at_reset` false: a recording) has no earliest time.
inline constexpr uint64_t kLevelGapSamples = 3;
/// `level_at_end`: the trace holds each DI level at its window's end (a gap8sim run's), so an edge at sample
/// k lies in window k, not k - 1.
std::vector<MeasuredEdge> measured_edges(const Trace& trace, const std::vector<uint64_t>& di1,
                                         bool merge_low_gaps, bool starts_at_reset,
                                         bool level_at_end = false);

/// One layer boundary of the simulated trace (one sample: several boundaries when layers have no samples).
struct LayerEdge {
    uint64_t sample = 0;      ///< the first sample after the edge
    int ends = -1;            ///< index of the layer with samples that ends here, or -1
    int starts = -1;          ///< index of the layer with samples that starts here, or -1
    std::vector<int> empty;   ///< layers without a sample of their own here (both edges in this window)
    bool free_before = false; ///< the time since the previous edge is outside every layer (between frames)
};

/// The boundaries of `layers` in time order (a boundary shared by touching layers is one edge, and so are
/// all boundaries in one sample). With `free_gaps` (the toggle convention), an interval no layer covers is
/// free: its length is not compared.
std::vector<LayerEdge> layer_edges(const std::vector<Marker>& layers, bool free_gaps);

/// The pairing of simulated edges with measured ones.
struct EdgeMatch {
    std::vector<int> partner; ///< per simulated edge: the index of its measured edge, or -1 (missing)
    size_t matched = 0;       ///< simulated edges with a partner
    size_t extra = 0;         ///< measured edges between the first and last paired ones that have none
    double cost = 0;          ///< the pairing's cost (see match_edges)
};

/// Pairs edges in order by dynamic programming over (simulated i, measured j) pairs. Between consecutive
/// pairs the measured interval dM must be within [dS / 2 - q, 2 dS + q] of the simulated one dS (q = the two
/// sample spacings, the edges' quantisation) and costs ((dM - dS) / (0.25 dS + q))^2; a free interval costs
/// nothing; each simulated edge without a partner costs 10, each measured edge skipped between pairs 10
/// (measured edges before the first and after the last pair are free: a recording may hold more). At most 4
/// consecutive edges of either side are skipped. Times in s. Throws TraceError when sim x meas edges exceed
/// 4e6 (memory).
EdgeMatch match_edges(const std::vector<double>& sim_s, const std::vector<bool>& free_before,
                      const std::vector<double>& meas_s, double quantum_s);

} // namespace gap8::trace
