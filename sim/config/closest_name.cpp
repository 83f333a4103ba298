#include "sim/config/closest_name.h"

#include <algorithm>
#include <vector>

namespace gap8::config {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string closest_name(std::string_view typed, std::span<const std::string> names) {
    if (typed.empty()) return {};
    const std::string* best = nullptr;
    for (const std::string& n : names)
        if (n.size() > typed.size() && n.starts_with(typed) && (!best || n.size() < best->size())) best = &n;
    if (best) return *best;
    std::size_t best_distance = std::max<std::size_t>(2, typed.size() / 4) + 1;
    for (const std::string& n : names) {
        const std::size_t d = edit_distance(typed, n);
        if (d < best_distance) best_distance = d, best = &n;
    }
    return best ? *best : std::string();
}

} // namespace gap8::config
