#pragma once
// RocketLogger .rld reader for file versions 2, 3 and 4, as strict as the reference Python reader
// (rocketlogger.md §1.6): every inconsistency is an RldError with the file, the byte offset and the rule.
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "sim/trace/power_trace.h"
#include "sim/trace/rld_format.h"

namespace gap8::trace {

/// A file that breaks a rule of the format.
class RldError : public TraceError {
  public:
    RldError(const std::string& file, uint64_t offset, const std::string& rule);
    std::string file;
    uint64_t offset;
    std::string rule;
};

/// The lead-in fields that are not part of TraceInfo.
struct RldCounts {
    uint16_t header_length = 0;
    uint32_t block_count = 0;
    uint64_t sample_count = 0;
    uint32_t comment_length = 0;
    uint16_t binary_count = 0, analog_count = 0;
    std::vector<uint16_t> raw_links; ///< valid links as stored (1-based in version 2)
};

class RldReader : public RowSource {
  public:
    /// Opens and checks a file; throws RldError (or TraceError if it cannot be opened).
    explicit RldReader(const std::string& path);
    /// Reads from a stream of `size` bytes named `name` (tests, the fuzz target).
    RldReader(std::unique_ptr<std::istream> in, uint64_t size, std::string name);

    const TraceInfo& info() const override { return info_; }
    const RldCounts& counts() const { return counts_; }
    /// Non-fatal findings, as the Python reader's warnings (unaligned comment, unused bits set).
    const std::vector<std::string>& warnings() const { return warnings_; }

    bool next_row(std::vector<int64_t>& row) override;
    /// Timestamps of the block that the last row came from.
    const BlockTime& block_time() const { return time_; }
    /// Timestamps of the first block, once a row has been read.
    const BlockTime& first_block_time() const { return first_time_; }
    uint64_t blocks_read() const { return block_index_; }

  private:
    void parse_header();
    void read_block();
    [[noreturn]] void fail(uint64_t offset, const std::string& rule) const;

    std::unique_ptr<std::istream> in_;
    uint64_t size_ = 0;
    std::string name_;
    TraceInfo info_;
    RldCounts counts_;
    std::vector<std::string> warnings_;
    std::vector<size_t> data_sizes_;
    std::vector<uint8_t> block_;
    size_t block_bytes_ = 0;
    uint64_t block_index_ = 0;
    size_t row_in_block_ = 0;
    bool block_loaded_ = false;
    BlockTime time_, first_time_;
    bool junk_bits_ = false;
};

} // namespace gap8::trace
