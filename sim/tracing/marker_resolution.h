#pragma once
// Which layers a run's layer pad cannot mark at a sample rate: the pad toggles at every layer boundary, and
// the trace holds its level at each sample's end, so two boundaries in one sample window cancel (a layer
// shorter than a sample leaves no edge). `gap8sim run --trace-dir` warns with the rate that would resolve
// them; the trace's comment lists such windows (power_channels.h, edge_groups) so that readers still label
// every layer as the run did.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/trace/logger_rates.h"

namespace gap8::trace {

/// One layer of one inference, by its two pad edges (ps from reset).
struct TimedLayer {
    std::string name;
    uint64_t start_ps = 0, end_ps = 0;
};

/// A layer, or the time between two inferences, whose two edges share a sample window.
struct UnmarkedInterval {
    size_t frame = 0;
    int layer = -1;   ///< index in its inference; -1: the time between inference `frame` and the next
    std::string name; ///< the layer's, or "between frames"
    double duration_s = 0;
};

struct MarkerResolution {
    std::vector<UnmarkedInterval> unmarked;
    double shortest_s = 0;           ///< the shortest time between two consecutive edges of the run
    uint32_t resolving_rate_Sps = 0; ///< the slowest logger rate whose spacing is at most shortest_s; 0: none
};

/// Checks every pair of consecutive edges of `frames` (each inference's layers, touching, in time order) at
/// `sample_rate_Sps`, with the window convention of the run's traces (an edge at t is in the window that
/// ends at or after t).
MarkerResolution marker_resolution(const std::vector<std::vector<TimedLayer>>& frames,
                                   uint32_t sample_rate_Sps);

/// The warning `gap8sim run` prints: the layers (by name, index and duration, counted over frames), the rate
/// and the one that would resolve them; empty when every layer has an edge of its own.
std::string marker_resolution_warning(const MarkerResolution& m, uint32_t sample_rate_Sps);

} // namespace gap8::trace
