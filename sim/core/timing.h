#pragma once
// Binds a RI5CY timing table (configs/gap8.yaml fc.timing or cluster.timing, gap8.md B1) to a
// decoded instruction: its base cycles and which dynamic rules apply.
#include "sim/core/core_timing_params.h"
#include "sim/isa/decoded.h"

namespace gap8 {

/// Fills insn.cycles, taken_extra, flags and counter_index.
void bind_timing(Decoded& insn, const CoreTimingParams& timing);

/// True for the CSRs that RI5CY accesses in 4 cycles (gap8.md B1); others take 1.
bool csr_is_slow(uint32_t number);

} // namespace gap8
