#pragma once
// The one place that formats configuration error messages:
//   "configs/my.yaml:12: fc.icache.ways: <what>"   (a file, with a line)
//   "configs/my.yaml: fc.icache.ways: <what>"      (a file, no line)
//   "-p fc.icache.ways: <what>"                    (a command-line override)
#include <string_view>

#include "sim/config/config.h"

namespace gap8::config {

/// The source name that apply_override() gives its settings.
inline constexpr std::string_view k_override_source = "-p";

/// "source:line" or "source" (line 0 means none).
std::string location(std::string_view source, int line);

/// A ConfigError about `path` (may be empty) at `source`/`line`.
ConfigError located_error(std::string_view source, int line, std::string_view path, std::string_view what);

} // namespace gap8::config
