#pragma once
// Peak L2 of one inference under the allocation strategies of workload.md D (and DORY's, C.6).
#include <cstdint>
#include <vector>

#include "kernels/net/network.h"

namespace gap8::plan {

/// Bytes one layer's parameters take in L2: its DORY blob (int8 weights + int64 k and lambda).
int64_t l2_params_bytes(const net::Layer& l);

/// Incremental allocator: every tensor has its own region for the whole inference: the input, every layer's
/// output (an Add writes in place into its first operand, so it adds nothing) and every layer's parameters.
/// The peak is the sum.
int64_t l2_incremental_bytes(const net::Network& net);

/// L2 bytes live while each layer runs, and their maximum.
struct L2Profile {
    std::vector<int64_t> live_bytes; ///< one per layer
    int64_t peak_bytes = 0;
    int peak_layer = 0;
};

/// Dynamic allocator: a tensor lives from the layer that produces it (the input: from layer 0) to the last
/// layer that reads it (an Add writes in place into its first operand, extending that buffer's life); a
/// layer's parameters are resident only while it runs.
L2Profile l2_dynamic(const net::Network& net);

/// Model of DORY's own allocator (C.6, A.5) as the deployed PULP-Dronet app uses it: the dynamic rule, plus
/// the next layer's blob prefetched into its second weight buffer, an output buffer for every layer (adds not
/// in place) and an input buffer of `input_buffer_bytes` (80,000 in the app: the 324x244 camera frame is
/// captured there and cropped in place).
L2Profile l2_dory_prefetch(const net::Network& net, int64_t input_buffer_bytes = 80000);

} // namespace gap8::plan
