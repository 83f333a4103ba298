#pragma once
// The functions of an ELF as sorted pc ranges, for the profile: which function a pc is in. Looked up
// once per executed instruction on the tracing loop, so the last range found is tried first.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace gap8::profile {

struct FunctionRange {
    std::string name;
    uint32_t lo = 0, hi = 0; ///< [lo, hi)
};

class FunctionTable {
  public:
    /// Index 0 is "?" (a pc in no function); `functions` need not be sorted; of two that overlap (an
    /// alias), the one that starts first (the first given, at the same address) is kept.
    explicit FunctionTable(std::vector<FunctionRange> functions);

    static constexpr uint32_t kUnknown = 0;
    uint32_t size() const { return uint32_t(names_.size()); }
    const std::string& name(uint32_t index) const { return names_[index]; }
    /// The function that contains `pc`, or kUnknown.
    uint32_t index_of(uint32_t pc) const {
        if (pc - last_lo_ < last_span_) return last_index_;
        return lookup(pc);
    }

  private:
    uint32_t lookup(uint32_t pc) const;

    std::vector<std::string> names_;
    std::vector<FunctionRange> ranges_; ///< sorted by lo; ranges_[i] is function i + 1
    mutable uint32_t last_lo_ = 0, last_span_ = 0, last_index_ = kUnknown;
};

} // namespace gap8::profile
