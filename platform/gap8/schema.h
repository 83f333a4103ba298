#pragma once
// The GAP8 configuration schema: every key of configs/gap8.yaml with its type, range and doc.
#include <span>

#include "sim/config/config.h"

namespace gap8 {

/// Every key of the GAP8 platform configuration, derived from param_decls() (in its order).
std::span<const config::Param> schema();

} // namespace gap8
