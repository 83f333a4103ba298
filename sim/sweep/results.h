#pragma once
// A sweep's results: one row per point in DIR/results.jsonl (the record) and DIR/results.csv (the same
// rows as a table), columns documented in sim/sweep/README.md; and DIR/sweep.json, which says which sweep
// and which gap8sim wrote them.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/sweep/point_config.h"
#include "sim/sweep/points.h"

namespace gap8::sweep {

using Row = nlohmann::ordered_json;

/// What the point's `gap8sim run POINT.yaml --json` left: its exit status or the signal that ended it,
/// its stdout (the report) and stderr (warnings, the error).
struct ChildOutcome {
    int exit_status = -1; ///< -1: ended by `signal`
    int signal = 0;
    std::string out, err;
};

/// The point's L2/L1 plan (gap8sim plan's totals), or why it could not be made.
struct PlanSummary {
    nlohmann::json totals; ///< null when `error` is set
    std::string error;
};

/// The result columns after the parameters, in order: name and meaning (the README's table).
struct Column {
    const char* name;
    const char* meaning;
};
extern const std::vector<Column> kResultColumns;

/// The row of a point: its parameters, the run's numbers from its report, the plan's L2 peaks; status "ok",
/// or "failed" with the error (the run's message, its exit status or the signal that ended it).
Row make_row(const Point& p, const ResolvedPoint& r, const PlanSummary& plan, const ChildOutcome& child,
             std::string_view version, std::string_view commit);

/// The header line of results.csv: point, status, config_hash, param.NAME for each parameter, the result
/// columns, error.
std::string csv_header(const std::vector<std::string>& param_names);
/// One row as a CSV line (RFC 4180 quoting; null is empty).
std::string csv_line(const Row& row, const std::vector<std::string>& param_names);

/// The rows of a results.jsonl (none if it does not exist); a line that is not a whole JSON object (a
/// process killed in the middle of a write) is skipped and counted in `bad_lines`.
std::vector<Row> read_rows(const std::string& jsonl_path, int* bad_lines = nullptr);

/// Writes DIR/results.jsonl and DIR/results.csv from `rows` sorted by point, each file whole or not at all.
void write_results(const std::string& dir, std::vector<Row> rows,
                   const std::vector<std::string>& param_names);

/// DIR/sweep.json's content: which sweep (file, hash of its points, count, parameters), which shard, which
/// gap8sim.
nlohmann::ordered_json manifest_json(const std::string& sweep_file, const std::string& sweep_hash,
                                     size_t points, const std::vector<std::string>& param_names,
                                     const std::optional<std::string>& shard, std::string_view version,
                                     std::string_view commit);
/// The sweep's identity: the hash of its points' hashes in order.
std::string sweep_hash(const std::vector<std::string>& point_hashes);
/// DIR/sweep.json, if there is one (a ConfigError naming it if it does not read).
std::optional<nlohmann::json> read_manifest(const std::string& dir);
/// Writes DIR/sweep.json whole.
void write_manifest(const std::string& dir, const nlohmann::ordered_json& manifest);

} // namespace gap8::sweep
