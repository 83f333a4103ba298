#pragma once
// The baseline of a cycle regression (`gap8sim regress record`): per run, the run file it came from (its
// path relative to the baseline and its content's SHA-256, and those of the files it names) and, per
// layer, the metrics (metrics.h); with the simulator's version and commit. Read back strictly: anything
// but a baseline of this version, written by record or by hand to the same rules, is a BaselineError
// that names the file and the JSON path.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/regress/metrics.h"

namespace gap8::regress {

inline constexpr const char* kBaselineFormat = "gap8sim regress baseline";
inline constexpr int kBaselineVersion = 1;

/// A bad baseline file: "FILE: runs[1].layers[0].cluster_cycles: expected a number, got \"x\"".
struct BaselineError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A file the run reads, besides the run file: its role (the run file's key, "model", "input", "opp").
struct InputFile {
    std::string key;
    std::string path; ///< as the run file resolves it, relative to the baseline's folder
    std::string sha256;
};

struct LayerRecord {
    int frame = 1;       ///< the inference, 1-based (a run file's `frames`)
    std::string layer;   ///< "03_ConvBNRelu3": the index and DORY's name
    MetricValues values; ///< the baseline's metrics set, the others unset
};

/// "03_ConvBNRelu3", or "frame 2 03_ConvBNRelu3" for any frame but the first.
std::string layer_label(const LayerRecord& layer);

struct RunRecord {
    std::string name;     ///< the run file's name without .yaml, unique in the baseline
    std::string run_file; ///< relative to the baseline's folder (or absolute, as recorded)
    std::string sha256;   ///< of the run file's content
    std::vector<InputFile> inputs;
    std::string network; ///< what ran (informative): "resblock-g1.0-bypass", "PenguiNet_32"
    std::vector<LayerRecord> layers;
};

struct Baseline {
    std::string gap8sim_version, gap8sim_commit; ///< the build that recorded it
    std::vector<std::size_t> metrics;            ///< indices into kMetrics, in kMetrics' order
    std::vector<RunRecord> runs;
};

nlohmann::ordered_json baseline_json(const Baseline& baseline);
/// Checks and reads a baseline document; `file` names it in the errors. No runs, a run without layers,
/// a duplicate run or layer, an unknown or missing field are errors.
Baseline parse_baseline(const nlohmann::json& doc, const std::string& file);
/// Reads and parses `path` (not JSON: a BaselineError with the parser's position).
Baseline read_baseline(const std::string& path);

} // namespace gap8::regress
