#pragma once
// Turning YAML text into validated settings: every key known, every value typed and in range.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/config/config.h"

namespace gap8::config {

/// A parsed YAML document, or why the text is not one (`error` set, at `line`, 0 = none).
struct YamlResult {
    YAML::Node root;
    int line = 0;
    std::string error;
};

/// Parses YAML text that holds one document; YAML errors are returned, not thrown.
YamlResult parse_yaml(std::string_view text);

/// Parses YAML text that holds one document. A syntax error, a second document ("---") and nesting
/// deeper than yaml-cpp's parser takes (YAML::DeepRecursion) are ConfigErrors at source:line.
YAML::Node load_yaml(std::string_view text, const std::string& source);

/// The most a configuration file may hold (configs/gap8.yaml, every key with its comment, is 15 KiB).
inline constexpr std::size_t k_max_config_file_bytes = std::size_t{1} << 20;

/// The whole text of a file. A file that cannot be opened or read, a directory and a file larger
/// than k_max_config_file_bytes (e.g. /dev/zero) are ConfigErrors naming it and the reason.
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
