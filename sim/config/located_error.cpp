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
    return ConfigError(fmt::format("{}{}{}: {}", location(source, line), sep, printable(path), what));
}

std::string printable(std::string_view text, std::size_t max_chars) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (i == max_chars) return out + "...";
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\\')
            out += "\\\\";
        else if (c >= 0x20 && c < 0x7F)
            out += static_cast<char>(c);
        else
            out += fmt::format("\\x{:02X}", c);
    }
    return out;
}

} // namespace gap8::config
