// libFuzzer target: the input is a YAML overlay laid over the built-in GAP8 configuration. Any input
// must end in success or a ConfigError, never another exception, a crash, a sanitizer report or a hang.
// A rejected overlay changes nothing; an accepted one loads (or is refused by a check across keys)
// and its dump parses back to the same values; every message is printable ASCII.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "tests/fuzz/config_fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace gap8;
    static const config::Config base = default_config();
    config::Config cfg = base;
    try {
        cfg.overlay(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    } catch (const config::ConfigError& e) {
        fuzz::check_message(e);
        fuzz::check_same_values(cfg, base); // all or nothing
        return 0;
    }
    fuzz::check_accepted(cfg);
    return 0;
}
