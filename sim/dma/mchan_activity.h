#pragma once
// The DMA's activity in the registry: `prefix`/{bytes_to_l1, bytes_from_l1, transfers_1d,
// transfers_2d, bursts, busy_cycles, l1_conflict_cycles, counter_waits}.
#include <string>

#include "sim/dma/mchan.h"
#include "sim/engine/activity_registry.h"

namespace gap8 {

void register_mchan_activity(ActivityRegistry& registry, const Mchan& dma, const std::string& prefix);

} // namespace gap8
