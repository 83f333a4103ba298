#pragma once
// The host reference inference: runs every layer of a network with ref/ops on one input image.
#include <string>
#include <vector>

#include "kernels/net/layer_params.h"
#include "kernels/net/network.h"
#include "kernels/ref/tensor.h"

namespace gap8::ref {

/// Share of the output bytes of a uint8 layer that are 0 and that are 255 (saturated).
struct ActivationStats {
    double zero_share = 0, saturated_share = 0;
};
ActivationStats activation_stats(const Tensor& t);

struct LayerResult {
    Tensor out;               ///< uint8 output (empty for the Linear layer)
    std::vector<int32_t> raw; ///< int32 outputs of the Linear layer
    ActivationStats stats;
};

struct InferResult {
    std::vector<LayerResult> layers;
    std::vector<int32_t> outputs; ///< the last layer's two int32 values: steering, collision logit
};

/// Throws std::invalid_argument naming the layer when `p` does not fit it (sizes of weights, k, lambda).
void check_params(const net::Layer& layer, const net::LayerParams& p);
/// Throws std::invalid_argument naming the layer when the input `a` does not have the layer's shape.
void check_input(const net::Layer& layer, const Tensor& a);
/// Runs one layer (check_input first); `a` is its input, `b` the Add's second operand (ignored otherwise).
LayerResult run_layer(const net::Layer& layer, const net::LayerParams& p, const Tensor& a, const Tensor* b);
/// Runs the whole network. The input's shape must be the network's.
InferResult infer(const net::Network& net, const net::NetParams& params, const Tensor& input);
/// One file of a layer dump: its name in the dump folder and its bytes.
struct DumpFile {
    std::string name;
    std::string bytes;
};
/// The files of a layer dump: one per layer, NN_<name>.u8 (HWC bytes) or NN_<name>.i32 (little-endian
/// int32), then index.txt with one line per layer file: index name dory_name H W C file. The caller writes
/// them (the CLI: each whole or absent).
std::vector<DumpFile> layer_dump(const net::Network& net, const InferResult& r);

} // namespace gap8::ref
