#pragma once
// The tidy CSV for scripts (traces/README.md, "Power traces"): one header line, time_s, then one column
// per channel in SI units with the unit in the name, then the derived currents, powers and the layer.
#include <fstream>

#include "sim/trace/atomic_file.h"
#include "sim/trace/power_channels.h"

namespace gap8::trace {

/// Column name of channel `ch` in the tidy CSV: "V1_V", "I1L_mA", "DI1".
std::string tidy_column(const Channel& ch);

class TidyCsvWriter : public RowSink {
  public:
    TidyCsvWriter(std::string path, TraceInfo info);
    void add_row(std::span<const int64_t> row) override;
    void finish() override;

  private:
    AtomicFile file_;
    TraceInfo info_;
    std::vector<Domain> domains_;
    MarkerTracker markers_;
    uint64_t samples_ = 0;
};

/// Reads a tidy CSV back: the raw channels exactly; rate from the time step; derived columns ignored
/// (they are recomputed), markers from the layer column. Block size = rate (1 Hz update), start time 0.
class TidyCsvReader : public RowSource {
  public:
    explicit TidyCsvReader(const std::string& path);
    const TraceInfo& info() const override { return info_; }
    bool next_row(std::vector<int64_t>& row) override;
    /// Markers from the layer column, complete once next_row() has returned false.
    std::vector<Marker> file_markers() const override { return markers_; }

  private:
    bool read_line(std::vector<std::string>& fields);
    [[noreturn]] void fail(const std::string& what) const;

    std::string path_;
    std::ifstream in_;
    uint64_t line_ = 0;
    TraceInfo info_;
    std::vector<int> column_channel_; ///< channel index per column, -1 for derived columns
    int layer_column_ = -1;
    std::vector<std::pair<uint64_t, std::vector<std::string>>> lookahead_; ///< (line, fields)
    uint64_t row_line_ = 0; ///< line of the row being parsed, for errors
    std::vector<Marker> markers_;
    uint64_t sample_ = 0;
};

} // namespace gap8::trace
