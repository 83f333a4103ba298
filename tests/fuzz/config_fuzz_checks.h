#pragma once
// Invariants the configuration fuzz targets check; a broken one aborts (a libFuzzer finding).
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "platform/gap8/load_params.h"
#include "sim/config/config.h"

namespace gap8::fuzz {

[[noreturn]] inline void finding(const char* what, std::string_view detail = {}) {
    std::fprintf(stderr, "FINDING: %s %.*s\n", what, static_cast<int>(detail.size()), detail.data());
    std::abort();
}

/// A message is one line of printable ASCII: user bytes are escaped, never echoed raw.
inline void check_message(const config::ConfigError& e) {
    const std::string_view msg = e.what();
    if (msg.empty()) finding("empty message");
    for (const char c : msg)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F)
            finding("unprintable byte in the message:", msg);
}

inline void check_same_values(const config::Config& a, const config::Config& b) {
    for (const config::Param& p : a.schema()) {
        bool same = true;
        switch (p.type) {
        case config::Type::UInt: same = a.get_uint(p.path) == b.get_uint(p.path); break;
        case config::Type::Double: same = a.get_double(p.path) == b.get_double(p.path); break;
        case config::Type::Bool: same = a.get_bool(p.path) == b.get_bool(p.path); break;
        case config::Type::String: same = a.get_string(p.path) == b.get_string(p.path); break;
        }
        if (!same) finding("values differ at", p.path);
    }
}

/// An accepted configuration loads or is refused by a ConfigError, and its dump reads back the same.
inline void check_accepted(const config::Config& cfg) {
    try {
        (void)load_params(cfg);
    } catch (const config::ConfigError& e) {
        check_message(e);
    }
    const std::string dump = cfg.dump_yaml();
    try {
        check_same_values(cfg, config::Config::parse(dump, "<dump>", cfg.schema()));
    } catch (const config::ConfigError& e) {
        finding("the dump does not parse back:", e.what());
    }
}

} // namespace gap8::fuzz
