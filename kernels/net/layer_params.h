#pragma once
// The integer parameters of a network: what DORY puts in each layer's blob plus the per-layer immediates.
#include <cstdint>
#include <string>
#include <vector>

namespace gap8::net {

/// One layer's parameters. Conv: weights [Cout][Kh][Kw][Cin/groups], k and lambda per output channel,
/// out = clip_u8((k*acc + lambda) >> shift). Add: out = clip_u8((a*add_m1 + b*add_m2) >> shift).
/// Linear: weights [Nout][Nin], raw int32 out. MaxPool: nothing.
struct LayerParams {
    std::vector<int8_t> weights;
    std::vector<int64_t> k, lambda;
    int shift = 0;
    int32_t add_m1 = 0, add_m2 = 0;
};

struct NetParams {
    std::string source;              ///< "synthetic seed 1" or the blob folder
    std::vector<LayerParams> layers; ///< one per layer of the network, same order
};

} // namespace gap8::net
