#pragma once
// The exact integer arithmetic of the deployed DORY + PULP-NN kernels (workload.md A.3, B.5): the oracle
// the simulated kernels must match bit for bit. Plain loops, no SIMD: clarity over speed.
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/ref/tensor.h"

namespace gap8::ref {

/// clip_u8((k*acc + lambda) >> shift) with 64-bit intermediates; >> is arithmetic (floor), as on RI5CY.
uint8_t requant_bn(int32_t acc, int64_t k, int64_t lambda, int shift);
/// clip_u8((a*m1 + b*m2) >> shift), 32-bit intermediates as pulp_nn_add.
uint8_t requant_add(uint8_t a, uint8_t b, int32_t m1, int32_t m2, int shift);

/// Geometry of a convolution; output size (in + 2*pad - kernel) / stride + 1.
struct ConvGeom {
    int kernel = 1, stride = 1, pad = 0, groups = 1, out_c = 1;
};

/// int32 accumulators of a convolution, HWC: sum over the window of uint8 act * int8 weight, zero padding
/// (a padded position contributes 0). Weights [out_c][k][k][in_c/groups].
std::vector<int32_t> conv_acc(const Tensor& in, std::span<const int8_t> weights, const ConvGeom& g,
                              net::Shape& out_shape);
/// conv_acc followed by requant_bn per output channel.
Tensor conv_bn_relu(const Tensor& in, std::span<const int8_t> weights, const ConvGeom& g,
                    std::span<const int64_t> k, std::span<const int64_t> lambda, int shift);
/// Max over kernel x kernel windows, stride `stride`, no padding; output floor((in - kernel) / stride) + 1.
Tensor maxpool(const Tensor& in, int kernel, int stride);
/// Element-wise requant_add; the shapes must be equal (std::invalid_argument otherwise).
Tensor add(const Tensor& a, const Tensor& b, int32_t m1, int32_t m2, int shift);
/// Fully connected on the flattened HWC input, weights [n_out][n_in], raw int32 results.
std::vector<int32_t> linear_out32(const Tensor& in, std::span<const int8_t> weights, int n_out);

} // namespace gap8::ref
