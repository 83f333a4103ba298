// libFuzzer target: the input is one -p assignment for the built-in GAP8 configuration. An input with
// a '=' is the whole "path=value"; any other input picks a key of the schema by its first byte and is
// the value of it. Any input must end in success or a ConfigError (nothing else); a rejected value
// changes nothing; an accepted one reads back as it dumps, loads or is refused by a ConfigError.
#include <cstdint>
#include <string>
#include <string_view>

#include "platform/gap8/default_config.h"
#include "sim/config/scalar.h"
#include "tests/fuzz/config_fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace gap8;
    static const config::Config base = default_config();
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    std::string assignment(input);
    if (input.find('=') == std::string_view::npos) {
        if (input.empty()) return 0;
        const auto schema = base.schema();
        const config::Param& p = schema[static_cast<uint8_t>(input[0]) % schema.size()];
        assignment = std::string(p.path) + "=" + std::string(input.substr(1));
    }
    config::Config cfg = base;
    try {
        cfg.apply_override(assignment);
    } catch (const config::ConfigError& e) {
        fuzz::check_message(e);
        fuzz::check_same_values(cfg, base);
        return 0;
    }
    // The value set is the value that -p of its own dumped form sets again.
    config::Config again = base;
    for (const config::Param& p : cfg.schema()) {
        if (cfg.origin(p.path) != "-p") continue;
        std::string text;
        switch (p.type) {
        case config::Type::UInt: text = config::format_value(p, cfg.get_uint(p.path)); break;
        case config::Type::Double: text = config::format_value(p, cfg.get_double(p.path)); break;
        case config::Type::Bool: text = config::format_value(p, cfg.get_bool(p.path)); break;
        case config::Type::String: text = config::format_value(p, cfg.get_string(p.path)); break;
        }
        again.apply_override(std::string(p.path) + "=" + text);
    }
    fuzz::check_same_values(cfg, again);
    fuzz::check_accepted(cfg);
    return 0;
}
