#include "sim/profile/function_table.h"

#include <algorithm>

namespace gap8::profile {

FunctionTable::FunctionTable(std::vector<FunctionRange> functions) : ranges_(std::move(functions)) {
    std::stable_sort(ranges_.begin(), ranges_.end(),
                     [](const FunctionRange& a, const FunctionRange& b) { return a.lo < b.lo; });
    // An alias (a second name at an address a function already covers) or an empty range is dropped.
    std::vector<FunctionRange> kept;
    for (FunctionRange& r : ranges_) {
        if (r.hi <= r.lo || (!kept.empty() && r.lo < kept.back().hi)) continue;
        kept.push_back(std::move(r));
    }
    ranges_ = std::move(kept);
    names_.push_back("?");
    for (const FunctionRange& r : ranges_)
        names_.push_back(r.name);
}

uint32_t FunctionTable::lookup(uint32_t pc) const {
    auto it = std::upper_bound(ranges_.begin(), ranges_.end(), pc,
                               [](uint32_t v, const FunctionRange& r) { return v < r.lo; });
    if (it == ranges_.begin() || pc >= std::prev(it)->hi) return kUnknown;
    --it;
    last_lo_ = it->lo;
    last_span_ = it->hi - it->lo;
    last_index_ = uint32_t(it - ranges_.begin()) + 1;
    return last_index_;
}

} // namespace gap8::profile
