#pragma once
// Reads the tidy CSV (traces/README.md, "Tidy CSV") back into a trace: the raw channels exactly, the
// rate from the time step; what it accepts and refuses is listed there ("Reading a tidy CSV").
#include <istream>
#include <memory>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

/// Reads a tidy CSV back: the raw channels exactly; rate from the time step; derived columns ignored
/// (they are recomputed), markers from the layer column. Block size = rate (1 Hz update), start time 0.
/// Every rule broken is a TraceError "FILE: line N: column C (NAME): ...".
class TidyCsvReader : public RowSource {
  public:
    explicit TidyCsvReader(const std::string& path);
    /// Reads from `in`, named `name` in errors (tests, the fuzz target).
    TidyCsvReader(std::unique_ptr<std::istream> in, std::string name);
    const TraceInfo& info() const override { return info_; }
    bool next_row(std::vector<int64_t>& row) override;
    /// Markers from the layer column, complete once next_row() has returned false.
    std::vector<Marker> file_markers() const override { return markers_; }
    /// Layers opened or closed by the layer column so far.
    uint64_t file_marker_changes() const override { return changes_; }

    /// Slowest and fastest rate a RocketLogger file holds (its sample_rate is a whole number of Sps).
    static constexpr uint32_t kMinRate_Sps = 1, kMaxRate_Sps = 64000;
    /// Longest line accepted, so that a file without newlines cannot take all memory.
    static constexpr size_t kMaxLineBytes = 1 << 20;

  private:
    void parse_header();
    void derive_rate();
    bool read_line(std::vector<std::string>& fields);
    /// time_s of the row in ps, checked for range.
    int64_t parse_time(const std::string& text) const;
    int64_t parse_value(const std::string& text, size_t column, const Channel& ch) const;
    [[noreturn]] void fail(const std::string& what) const;

    std::string path_;
    std::unique_ptr<std::istream> in_;
    uint64_t line_ = 0;
    TraceInfo info_;
    std::vector<int> column_channel_; ///< channel index per column after time_s, -1 for derived columns
    std::vector<std::string> column_names_;
    int layer_column_ = -1;
    std::vector<std::pair<uint64_t, std::vector<std::string>>> lookahead_; ///< (line, fields)
    uint64_t row_line_ = 0;     ///< line of the row being parsed, for errors
    int64_t first_time_ps_ = 0; ///< time_s of the first row
    int64_t step_ps_ = 0;       ///< the first time step; 0 with fewer than two rows
    std::vector<Marker> markers_;
    uint64_t changes_ = 0;
    uint64_t sample_ = 0;
};

} // namespace gap8::trace
