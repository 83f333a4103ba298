#pragma once
// The default GAP8 platform: configs/gap8.yaml as built into the library.
#include "platform/gap8/schema.h"
#include "sim/config/config.h"

namespace gap8 {

/// The name errors and dumps give the built-in configuration.
inline constexpr const char* k_default_config_source = "<built-in configs/gap8.yaml>";

/// configs/gap8.yaml (embedded at build time) parsed and validated against gap8::schema(): parsed once per
/// process, each call returns a copy of it.
config::Config default_config();

} // namespace gap8
