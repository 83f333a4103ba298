#pragma once
// A network given as a file (`gap8sim run --model`, `gap8sim plan --model`): an integerized ONNX graph
// (kernels/onnx) or a network YAML (kernels/netfile); its input (--input) and DORY's expected per-layer
// outputs (--expected).
#include <memory>
#include <string>
#include <vector>

#include "kernels/run/network_run.h"

namespace gap8::session {

/// FILE.onnx (any case of the extension).
bool is_onnx(const std::string& path);

/// Reads FILE.onnx (with DORY's --Bn_Relu_Bits: 32 or 64) or FILE.yaml / .yml; anything else, or a file that
/// does not read, is a std::runtime_error naming it.
std::shared_ptr<const run::ModelNetwork> load_model(const std::string& path, int bn_bits);

/// The model's input from --input: "synthetic" (deterministic pseudo-random bytes of the input's shape from
/// `seed`), a DORY input.txt (*.txt), a binary PGM of the input's size (*.pgm, one channel), or a raw binary
/// of the input tensor in HWC order (anything else: exactly H*W*C bytes).
ref::Tensor load_model_input(const std::string& spec, const net::Shape& shape, uint64_t seed);

/// DORY's out_layerN.txt of every layer in `dir`, in HWC order; a missing file or one whose values do not
/// fit the layer is a std::runtime_error naming it.
std::vector<std::vector<int64_t>> load_expected(const std::string& dir, const net::Network& net);

} // namespace gap8::session
