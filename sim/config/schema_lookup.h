#pragma once
// Questions about a schema: is this path a key, a group of keys, or a near miss of one?
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/config/config.h"

namespace gap8::config {

/// Index of the leaf `path` in `schema`, if it is one.
std::optional<std::size_t> find_leaf(std::span<const Param> schema, std::string_view path);

/// True when `path` names a group of keys (a YAML map), e.g. "fc.icache"; "" is the top level.
bool is_group(std::span<const Param> schema, std::string_view path);

/// The names one level below group `path`, in schema order: "fc" -> cluster_id, core_id, icache, timing.
std::vector<std::string_view> child_names(std::span<const Param> schema, std::string_view path);

/// " (did you mean fc.timing.mulh_cycles?)" when `path` is a near miss of a key or group, else "".
std::string suggestion(std::span<const Param> schema, std::string_view path);

/// Throws std::logic_error if the schema is malformed: an empty or duplicate path, a path that is
/// both a key and a group, a group whose keys are not contiguous (dump_yaml nests by order), an
/// empty range.
void check_schema(std::span<const Param> schema);

} // namespace gap8::config
