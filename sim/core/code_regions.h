#pragma once
// Named code regions: PC ranges (from the functions of an ELF) that a core's cycles are attributed to,
// e.g. "im2col", "matmul", "dma_wait". The table is built once, off the hot path; a core looks it up
// only when control leaves the straight line (sim/core/region_clock.h).
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gap8 {

/// A table that cannot be built (overlapping ranges of two regions, too many regions, a bad name).
class CodeRegionError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

/// A region and the function-name prefixes that belong to it: {"im2col", {"pulp_nn_im2col",
/// "pulp_nn_zero_mem"}}.
struct CodeRegionSpec {
    std::string name;
    std::vector<std::string> prefixes;
};

/// A function's code: [lo, hi).
struct CodeFunction {
    std::string name;
    uint32_t lo = 0, hi = 0;
};

class CodeRegions {
  public:
    /// Regions including "other" (index 0): the per-core counters are a fixed array of this size.
    static constexpr uint32_t kMaxRegions = 16;
    static constexpr uint8_t kOther = 0;

    /// [lo, hi) belongs to `region` (an index into names()).
    struct Range {
        uint32_t lo = 0, hi = 0;
        uint8_t region = kOther;
    };
    /// The largest stretch of addresses around a pc that is in one region: [lo, lo + span] (inclusive,
    /// so that the whole address space is one slice); the gaps between ranges are "other".
    struct Slice {
        uint32_t lo = 0, span = ~0u;
        uint8_t region = kOther;
        bool contains(uint32_t pc) const { return pc - lo <= span; }
    };

    /// `names` without "other" (it becomes index 0; region i + 1 is names[i]); `ranges` index the full
    /// list. Ranges of one region that touch or overlap are merged. CodeRegionError for ranges of two
    /// regions that overlap, an empty range, a bad region index, a name that is empty, repeated, "other"
    /// or has a '/' (it is a registry path component), or more than kMaxRegions - 1 names.
    CodeRegions(std::vector<std::string> names, std::vector<Range> ranges);

    /// The table for `specs` over `functions`: a function whose name starts with one of a spec's
    /// prefixes belongs to that spec's region (the longest matching prefix wins; on equal lengths, the
    /// earlier spec). Functions that match nothing are "other". CodeRegionError also for an empty prefix,
    /// one in two specs, or one that no function's name begins.
    static CodeRegions from_functions(std::span<const CodeRegionSpec> specs,
                                      std::span<const CodeFunction> functions);

    /// Region names, "other" first.
    const std::vector<std::string>& names() const { return names_; }
    uint32_t count() const { return static_cast<uint32_t>(names_.size()); }
    /// Sorted by address, non-overlapping.
    std::span<const Range> ranges() const { return ranges_; }
    /// The slice that contains `pc`.
    Slice slice_at(uint32_t pc) const;
    uint8_t region_at(uint32_t pc) const { return slice_at(pc).region; }

  private:
    std::vector<std::string> names_;
    std::vector<Range> ranges_;
};

/// Parses "im2col=pulp_nn_im2col,pulp_nn_zero_mem;matmul=pulp_nn_matmul" (regions separated by ';',
/// prefixes by ','; spaces around names are ignored). CodeRegionError names what is wrong.
std::vector<CodeRegionSpec> parse_code_region_specs(std::string_view text);

} // namespace gap8
