#pragma once
// `gap8sim sweep merge DIR... -o OUT`: the shards of one sweep joined into one results folder.
#include <string>
#include <vector>

namespace gap8::sweep {

struct MergeSummary {
    size_t points = 0;        ///< in the sweep
    size_t rows = 0;          ///< in OUT
    size_t failed = 0;        ///< of them, "failed"
    std::vector<int> missing; ///< points no input has
};

/// Joins the results of `dirs` into `out` (results.jsonl, results.csv sorted by point, sweep.json without
/// a shard). Throws config::ConfigError, before writing anything, when a folder has no sweep.json, when
/// the folders hold different sweeps (their hashes differ) or were written by different gap8sim commits,
/// when two give one point different "ok" rows, or when `out` holds another sweep.
MergeSummary merge_sweeps(const std::vector<std::string>& dirs, const std::string& out);

} // namespace gap8::sweep
