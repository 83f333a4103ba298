#pragma once
// The tidy CSV for scripts (traces/README.md, "Power traces"): one header line, time_s, then one column
// per channel in SI units with the unit in the name, then the derived currents, powers and the layer.
#include <span>

#include "sim/trace/atomic_file.h"
#include "sim/trace/power_channels.h"

namespace gap8::trace {

/// A unit's column suffix in the tidy CSV and the power of ten the column is in ("_mA": -3).
struct TidyUnit {
    Unit unit;
    const char* suffix;
    int shift;
};
/// The units that have a suffix; the others (binary, unit-less, undefined) have none.
std::span<const TidyUnit> tidy_units();
/// The entry of `unit`, or nullptr.
const TidyUnit* tidy_unit(Unit unit);
/// The power of ten a tidy-CSV column of `ch` is written in: its scale minus the unit's shift (V1: -8).
int tidy_exponent(const Channel& ch);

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

} // namespace gap8::trace
