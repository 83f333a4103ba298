#pragma once
// Turning YAML text into validated settings: every key known, every value typed and in range.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/config/config.h"

namespace gap8::config {

/// Parses YAML text; a syntax error is a ConfigError at source:line.
YAML::Node load_yaml(std::string_view text, const std::string& source);

/// The whole text of a file; an unreadable file is a ConfigError naming it.
std::string read_text_file(const std::string& path);

/// Every leaf a YAML document sets, in document order. Unknown keys, duplicate keys, maps where
/// values belong (and the reverse), wrong types and out-of-range values are ConfigErrors naming
/// source, line and dotted path. A null document sets nothing.
std::vector<Setting> read_settings(const YAML::Node& root, const std::string& source,
                                   std::span<const Param> schema);

/// One leaf: `node` must be a scalar valid for schema[index]; `line` locates errors (0 = none).
Setting read_leaf(const YAML::Node& node, std::span<const Param> schema, std::size_t index,
                  const std::string& source, int line);

} // namespace gap8::config
