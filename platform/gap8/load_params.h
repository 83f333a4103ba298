#pragma once
// From a validated configuration to the typed GAP8 parameters the simulator is built from.
#include "platform/gap8/params.h"
#include "sim/config/config.h"

namespace gap8 {

/// Fills Gap8Params from a configuration made with gap8::schema(). Besides the per-key checks
/// the schema already made, checks what spans keys and throws config::ConfigError naming the
/// key and where it was set: the icache holds at least one set (size >= ways * line), each
/// region ends within the 32-bit address space, and no two regions (FC TCDM alias included)
/// overlap, and the runtime's cluster stacks are word multiples that fit in L1.
Gap8Params load_params(const config::Config& cfg);

} // namespace gap8
