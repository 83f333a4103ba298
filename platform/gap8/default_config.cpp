#include "platform/gap8/default_config.h"

namespace gap8 {
namespace embedded {
extern const char* const gap8_default_yaml; // cmake/EmbedFile.cmake
} // namespace embedded

config::Config default_config() {
    // Parsed once per process (yaml-cpp takes ~30 M host instructions for it); callers get copies.
    static const config::Config parsed =
        config::Config::parse(embedded::gap8_default_yaml, k_default_config_source, schema());
    return parsed;
}

} // namespace gap8
