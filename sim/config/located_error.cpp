#include "sim/config/located_error.h"

#include <fmt/format.h>

namespace gap8::config {

std::string location(std::string_view source, int line) {
    if (line > 0) return fmt::format("{}:{}", source, line);
    return std::string(source);
}

ConfigError located_error(std::string_view source, int line, std::string_view path, std::string_view what) {
    // "-p path: ..." (or "--fc-mhz clocks.fc_mhz: ...") reads like the command line it came from.
    const char* sep = source.starts_with('-') ? " " : ": ";
    if (path.empty()) return ConfigError(fmt::format("{}: {}", location(source, line), what));
    return ConfigError(fmt::format("{}{}{}: {}", location(source, line), sep, path, what));
}

} // namespace gap8::config
