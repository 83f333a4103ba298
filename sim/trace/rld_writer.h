#pragma once
// Streaming RocketLogger .rld writer (file version 4, or 3 on request), rocketlogger.md §1 and §6.
#include <memory>
#include <string>
#include <vector>

#include "sim/trace/atomic_file.h"
#include "sim/trace/power_trace.h"

namespace gap8::trace {

/// What finish() does with the samples of a last, partial block: the format allows full blocks only.
enum class TailPolicy {
    PadWithLast, ///< repeat the last sample up to a full block (default: nothing measured is lost)
    Drop,        ///< drop the leftover samples
};

/// Writes blocks to PATH.partial (an AtomicFile) row by row, holding one row (not a block: a block is up to
/// kMaxWriterBlockSize rows); finish() handles the tail, rewrites the counts in the header and renames the
/// file to PATH. Destroyed without finish(), it removes PATH.partial.
class RldWriter : public RowSink {
  public:
    RldWriter(std::string path, TraceInfo info, TailPolicy tail = TailPolicy::PadWithLast);

    /// One sample: a value per channel (binary 0/1, analog raw int32 in the channel's scale).
    void add_row(std::span<const int64_t> row) override;
    void finish() override;

    uint64_t samples_written() const { return blocks_ * info_.block_size; }
    /// Samples added to (PadWithLast) or removed from (Drop) the last block by finish().
    uint64_t tail_samples() const { return tail_samples_; }

  private:
    void write_header();
    void drop_partial_block();
    [[noreturn]] void fail(const std::string& what);

    std::string path_;
    TraceInfo info_;
    TailPolicy tail_;
    std::unique_ptr<AtomicFile> file_; ///< null after finish() or an error
    std::vector<uint8_t> row_;         ///< the bytes of one row (or of a block's timestamps) being written
    size_t rows_in_block_ = 0;
    uint64_t blocks_ = 0, tail_samples_ = 0;
    std::vector<int64_t> last_row_;
};

/// Little-endian stores, used by the writers and the tests.
void put_le(std::vector<uint8_t>& out, uint64_t value, int bytes);

} // namespace gap8::trace
