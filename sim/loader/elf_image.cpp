// Lookups in a parsed image: symbol by name, name by address.
#include "sim/loader/elf.h"

#include <algorithm>
#include <fmt/format.h>

namespace gap8::loader {

std::optional<uint32_t> ElfImage::symbol(const std::string& name) const {
    for (const Symbol& s : symbols)
        if (s.name == name) return s.value;
    return std::nullopt;
}

std::string ElfImage::describe(uint32_t addr) const {
    const auto after = std::upper_bound(symbols.begin(), symbols.end(), addr,
                                        [](uint32_t a, const Symbol& s) { return a < s.value; });
    const Symbol* found = nullptr;
    // The innermost sized symbol containing addr: the highest value wins; on a tie, the first in sort order.
    for (auto it = after; it != symbols.begin();) {
        --it;
        if (found && it->value != found->value) break;
        if (it->size != 0 && addr - it->value < it->size) found = &*it;
    }
    if (!found) {
        // Otherwise a size-0 function (an assembly label) runs until the next function.
        const auto nearest = std::find_if(std::make_reverse_iterator(after), symbols.rend(),
                                          [](const Symbol& s) { return s.is_function; });
        if (nearest == symbols.rend()) return "";
        const auto first = std::find_if(symbols.begin(), symbols.end(),
                                        [&](const Symbol& s) { return s.value == nearest->value; });
        for (auto it = first; it != symbols.end() && it->value == nearest->value; ++it)
            if (it->is_function && it->size == 0) {
                found = &*it;
                break;
            }
        if (!found) return "";
    }
    const uint32_t offset = addr - found->value;
    return offset == 0 ? found->name : fmt::format("{}+{:#x}", found->name, offset);
}

} // namespace gap8::loader
