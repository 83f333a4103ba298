#include "sim/config/schema_lookup.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "sim/config/closest_name.h"

namespace gap8::config {
namespace {

bool under(std::string_view path, std::string_view group) {
    return group.empty() ||
           (path.size() > group.size() && path.starts_with(group) && path[group.size()] == '.');
}

/// Every leaf and every group (each proper prefix ending before a '.'), in schema order.
std::vector<std::string_view> all_names(std::span<const Param> schema) {
    std::vector<std::string_view> names;
    for (const Param& p : schema) {
        for (std::size_t dot = p.path.find('.'); dot != std::string_view::npos;
             dot = p.path.find('.', dot + 1))
            names.push_back(p.path.substr(0, dot));
        names.push_back(p.path);
    }
    return names;
}

std::optional<std::string_view> nearest(std::span<const Param> schema, std::string_view path) {
    const std::vector<std::string_view> names = all_names(schema);
    std::optional<std::string_view> best;
    // 1. A truncated name ("fc.timing.mulh" -> "fc.timing.mulh_cycles"): the shortest completion.
    for (const std::string_view n : names)
        if (n.starts_with(path) && (!best || n.size() < best->size())) best = n;
    if (best) return best;
    // 2. A name given without its group ("icache.ways" -> "fc.icache.ways").
    for (const std::string_view n : names)
        if (n.ends_with(path) && n[n.size() - path.size() - 1] == '.') return n;
    // 3. A typo: the closest name within a few edits.
    std::size_t best_distance = std::max<std::size_t>(2, path.size() / 4) + 1;
    for (const std::string_view n : names) {
        const std::size_t d = edit_distance(path, n);
        if (d < best_distance) best_distance = d, best = n;
    }
    return best;
}

} // namespace

std::optional<std::size_t> find_leaf(std::span<const Param> schema, std::string_view path) {
    for (std::size_t i = 0; i < schema.size(); ++i)
        if (schema[i].path == path) return i;
    return std::nullopt;
}

bool is_group(std::span<const Param> schema, std::string_view path) {
    return std::any_of(schema.begin(), schema.end(), [&](const Param& p) { return under(p.path, path); });
}

std::vector<std::string_view> child_names(std::span<const Param> schema, std::string_view path) {
    std::vector<std::string_view> names;
    const std::size_t skip = path.empty() ? 0 : path.size() + 1;
    for (const Param& p : schema) {
        if (!under(p.path, path)) continue;
        const std::string_view rest = p.path.substr(skip);
        const std::string_view name = rest.substr(0, rest.find('.'));
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    return names;
}

std::string suggestion(std::span<const Param> schema, std::string_view path) {
    const auto n = nearest(schema, path);
    return n ? fmt::format(" (did you mean {}?)", *n) : std::string();
}

void check_schema(std::span<const Param> schema) {
    const auto bad = [](const Param& p, std::string_view why) {
        return std::logic_error(fmt::format("config schema: {}: {}", p.path, why));
    };
    for (std::size_t i = 0; i < schema.size(); ++i) {
        const Param& p = schema[i];
        if (p.path.empty() || p.path.starts_with('.') || p.path.ends_with('.') ||
            p.path.find("..") != std::string_view::npos)
            throw bad(p, "malformed path");
        if ((p.type == Type::UInt || p.type == Type::Double) && p.min > p.max) throw bad(p, "min > max");
        for (std::size_t j = 0; j < schema.size(); ++j) {
            if (j != i && schema[j].path == p.path) throw bad(p, "duplicate path");
            if (under(schema[j].path, p.path)) throw bad(p, "is both a key and a group");
        }
    }
    // Each group's keys must be contiguous, or dump_yaml would write the group twice.
    for (const std::string_view group : all_names(schema)) {
        bool inside = false, left = false;
        for (const Param& p : schema) {
            const bool in = p.path == group || under(p.path, group);
            if (in && left) throw bad(p, fmt::format("the keys of group {} are not contiguous", group));
            if (inside && !in) left = true;
            inside = inside || in;
        }
    }
}

} // namespace gap8::config
