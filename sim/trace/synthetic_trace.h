#pragma once
// A synthetic power trace in the simulation's channel set, for tests, demos and the fuzz seeds:
// idle FC, then layers with cluster activity, DI1 high during each layer, deterministic noise.
#include <string>
#include <vector>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

struct SyntheticSpec {
    uint16_t file_version = 4;
    uint32_t sample_rate_Hz = 1000;
    uint32_t block_size = 1000;
    uint64_t samples = 3000;
    std::vector<std::string> layers = {"conv1", "dw2", "fc3"};
    double vdd_V = 1.2;
};

/// The trace described by `spec`; layer names go into the comment as "layers=a,b,c".
Trace synthetic_trace(const SyntheticSpec& spec);

/// Raw values of one domain for a current in A: the low range saturates and is flagged invalid
/// beyond kLowRangeLimit_A, as the logger does. Writes IL (10 pA), IH (1 nA) and the valid flag.
void encode_current(double current_A, int64_t& low, int64_t& high, int64_t& valid);

} // namespace gap8::trace
