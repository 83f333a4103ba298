#pragma once
// The one place that formats configuration error messages:
//   "configs/my.yaml:12: fc.icache.ways: <what>"   (a file, with a line)
//   "configs/my.yaml: fc.icache.ways: <what>"      (a file, no line)
//   "-p fc.icache.ways: <what>"                    (a command-line override)
#include <cstddef>
#include <string>
#include <string_view>

#include "sim/config/config.h"

namespace gap8::config {

/// The source name that apply_override() gives its settings.
inline constexpr std::string_view k_override_source = "-p";

/// "source:line" or "source" (line 0 means none).
std::string location(std::string_view source, int line);

/// A ConfigError about `path` (may be empty) at `source`/`line`; `path` is shown as printable() does.
ConfigError located_error(std::string_view source, int line, std::string_view path, std::string_view what);

/// User text made safe to echo in a message: printable ASCII is kept, any other byte becomes \xNN
/// (and '\\' becomes "\\\\"), and text longer than `max_chars` is cut with "...".
std::string printable(std::string_view text, std::size_t max_chars = 80);

} // namespace gap8::config
