#pragma once
// Aligning a measured trace with a simulated one by the cross-correlation of their total power, for
// measurements without the layer GPIO (DI1).
#include <cstdint>

#include "sim/trace/power_integral.h"

namespace gap8::trace {

struct XcorrResult {
    double offset_s = 0;       ///< measured time of simulated time 0
    double correlation = 0;    ///< Pearson correlation of the two at that offset
    double coarse_step_s = 0;  ///< lag step (and resampling step) of the first, exhaustive search
    double final_step_s = 0;   ///< lag step of the last refinement
    int stages = 0;            ///< searches made (the coarse one and the refinements); 0: nothing tried
                               ///< (the traces are too short to overlap by two coarse steps)
    uint64_t evaluations = 0;  ///< offsets whose correlation was computed
    uint64_t sample_pairs = 0; ///< sample pairs multiplied in all (the cost)
};

/// Direct search, coarse to fine: every lag at a coarse step g0 (both traces averaged over windows of g0,
/// g0 = max(the coarser sample spacing, sqrt(lag range x overlap / 2e7)) so that the search costs about 2e7
/// products), then four coarse steps around the best at 1/8 of the step, until the step is at most the finer
/// spacing, the windows being those of the coarser trace. Overlaps shorter than 3/4 of the shorter trace are
/// not considered. The correlation is Pearson's: an offset and a gain between the two do not change it.
XcorrResult xcorr_offset(const PowerIntegral& measured, const PowerIntegral& simulated);

} // namespace gap8::trace
