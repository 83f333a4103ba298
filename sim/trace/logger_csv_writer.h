#pragma once
// The RocketLogger's own CSV layout (rocketlogger.md §2): ten header lines, labels with scales, raw integers.
#include "sim/trace/atomic_file.h"
#include "sim/trace/power_trace.h"

namespace gap8::trace {

class LoggerCsvWriter : public RowSink {
  public:
    LoggerCsvWriter(std::string path, TraceInfo info);
    void add_row(std::span<const int64_t> row) override;
    /// Rewrites Block Count and Sample Count in place (fixed width 20), then renames the file.
    void finish() override;

  private:
    AtomicFile file_;
    TraceInfo info_;
    long counts_at_ = 0; ///< offset of the Block Count value
    uint64_t samples_ = 0;
};

} // namespace gap8::trace
