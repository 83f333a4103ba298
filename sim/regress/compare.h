#pragma once
// A run measured again against its baseline record: per layer, every value that moved and whether it moved
// beyond the tolerance; layers that are gone or new; or the reason the run has no numbers now.
#include <cstddef>
#include <string>
#include <vector>

#include "sim/regress/baseline.h"
#include "sim/regress/tolerance.h"

namespace gap8::regress {

struct ValueMove {
    std::size_t metric = 0; ///< index into kMetrics
    double baseline = 0, now = 0;
    bool beyond = false; ///< beyond the tolerance
};

struct LayerComparison {
    enum class Presence { Both, Missing, New }; ///< Missing: in the baseline only; New: in this run only
    std::string label;                          ///< layer_label()
    Presence presence = Presence::Both;
    std::vector<ValueMove> moves; ///< every value of the baseline's metrics that differs, in kMetrics' order
    bool failed() const;
};

struct RunComparison {
    std::string run;   ///< the run's name
    std::string error; ///< set: the run gave no numbers to compare (it failed, or its check did)
    std::vector<LayerComparison> layers;
    std::size_t values_compared = 0;
    double seconds = 0; ///< host time of the run
    bool failed() const { return !error.empty() || failed_layers() > 0; }
    std::size_t failed_layers() const;
};

/// Compares `now` (the run's layers, every metric set) with `baseline` on the baseline's `metrics`.
RunComparison compare_run(const RunRecord& baseline, const std::vector<LayerRecord>& now,
                          const std::vector<std::size_t>& metrics, const Tolerances& tolerances);

/// "cluster_cycles 1234 -> 1300 (+66, +5.35 %; tolerance 0 %)"
std::string move_text(const ValueMove& move, const Tolerances& tolerances);
/// The failed layers of `c`, one line each with what moved beyond the tolerance: "  RUN LAYER: ..." lines
/// (the run's error alone when it has one).
std::string failure_text(const RunComparison& c, const Tolerances& tolerances);

} // namespace gap8::regress
