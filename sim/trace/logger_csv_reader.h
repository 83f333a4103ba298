#pragma once
// Reads the RocketLogger's own CSV (rocketlogger.md §2): what the logger writes with --format=csv, and what
// `gap8sim trace convert --to logger-csv` and `gap8sim run --trace-dir` (power.csv) write. What it accepts
// and refuses: traces/README.md, "Logger CSV".
#include <istream>
#include <memory>
#include <optional>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

/// The ten header lines (File Version, Block Size, Block Count, Sample Count, Sample Rate, MAC Address,
/// Start Time, Comment, an empty line), the column labels ("V1 [10nV]": name, scale and unit; DI<n> binary,
/// *_valid range-valid flags, linked from the current of the same name), then one row per sample of raw
/// integers, the first of each block led by its realtime timestamp. Streams; every rule broken is a
/// TraceError "FILE: line N: ...".
class LoggerCsvReader : public RowSource {
  public:
    explicit LoggerCsvReader(const std::string& path);
    /// Reads from `in`, named `name` in errors (tests).
    LoggerCsvReader(std::unique_ptr<std::istream> in, std::string name);
    const TraceInfo& info() const override { return info_; }
    bool next_row(std::vector<int64_t>& row) override;

    /// The header's Block Count and Sample Count, as written (the logger rewrites them after every block).
    uint64_t stated_blocks() const { return stated_blocks_; }
    uint64_t stated_samples() const { return stated_samples_; }
    /// What does not stop the reading: counts that disagree with the rows (known once next_row() has returned
    /// false), a header line it does not know.
    const std::vector<std::string>& warnings() const { return warnings_; }

    /// Longest line accepted, so that a file without newlines cannot take all memory.
    static constexpr size_t kMaxLineBytes = 1 << 20;

  private:
    void parse_header();
    void parse_labels(const std::string& line);
    /// Parses `line` (line number `number`) as a row into `row`.
    void parse_row(const std::string& line, std::vector<int64_t>& row);
    bool read_line(std::string& line);
    [[noreturn]] void fail(const std::string& what) const;

    std::string path_;
    std::unique_ptr<std::istream> in_;
    uint64_t line_ = 0;
    TraceInfo info_;
    uint64_t stated_blocks_ = 0, stated_samples_ = 0;
    bool have_start_ = false;
    uint64_t samples_ = 0;
    bool done_ = false;
    std::vector<std::string> warnings_;
    std::vector<std::string> fields_;
    /// The first row, read with the header so that its timestamp dates the trace before any row is asked for.
    std::optional<std::vector<int64_t>> first_row_;
    uint64_t first_row_line_ = 0;
};

} // namespace gap8::trace
