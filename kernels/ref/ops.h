#pragma once
// The exact integer arithmetic of the deployed DORY + PULP-NN kernels (workload.md A.3, B.5): the oracle
// the simulated kernels must match bit for bit. Plain loops, no SIMD
// intrinsics (the compiler vectorises the convolution's contiguous dot products).
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/ref/tensor.h"

namespace gap8::ref {

/// clip_u8((k*acc + lambda) >> shift); >> is arithmetic (floor), as on RI5CY. bn_bits 64: 64-bit
/// intermediates (PULP-NN's 64bit/ variant); 32: the product and the sum wrap in 32 bits and the shift is
/// taken modulo 32, as the 32bit/ variant computes them on the cores (k, lambda are int32 there).
uint8_t requant_bn(int32_t acc, int64_t k, int64_t lambda, int shift, int bn_bits = 64);
/// clip_u8((a*m1 + b*m2) >> shift), 32-bit intermediates as pulp_nn_add.
uint8_t requant_add(uint8_t a, uint8_t b, int32_t m1, int32_t m2, int shift);
/// PULP-NN's average: mul 0: sum / kk; else clip_u8((sum*mul / kk + add) >> shift), 32-bit (pulp_nn_avgpool).
uint8_t requant_avg(uint32_t sum, uint32_t kk, int32_t mul, int32_t add, int shift);

/// Geometry of a convolution: its window, groups and output channels.
struct ConvGeom {
    net::Window win;
    int groups = 1, out_c = 1;
};

/// int32 accumulators of a convolution, HWC: sum over the window of uint8 act * int8 weight, zero padding
/// (a padded position contributes 0). Weights [out_c][kh][kw][in_c/groups].
std::vector<int32_t> conv_acc(const Tensor& in, std::span<const int8_t> weights, const ConvGeom& g,
                              net::Shape& out_shape);
/// requant_bn of each accumulator with its channel's k and lambda (HWC, `shape.c` channels).
Tensor bn_relu(const std::vector<int32_t>& acc, const net::Shape& shape, std::span<const int64_t> k,
               std::span<const int64_t> lambda, int shift, int bn_bits = 64);
/// conv_acc followed by requant_bn per output channel.
Tensor conv_bn_relu(const Tensor& in, std::span<const int8_t> weights, const ConvGeom& g,
                    std::span<const int64_t> k, std::span<const int64_t> lambda, int shift, int bn_bits = 64);
/// Max over the window (padding never wins: it is skipped), output window_out() per axis.
Tensor maxpool(const Tensor& in, const net::Window& win);
/// Average over the window (the padded positions count in kh*kw and add 0, as PULP-NN's divisor is the
/// kernel size), requant_avg per output.
Tensor avgpool(const Tensor& in, const net::Window& win, int32_t mul, int32_t add, int shift);
/// Element-wise requant_add; the shapes must be equal (std::invalid_argument otherwise).
Tensor add(const Tensor& a, const Tensor& b, int32_t m1, int32_t m2, int shift);
/// Fully connected on the flattened HWC input, weights [n_out][n_in], raw int32 results (+ int8 bias[o]
/// when `bias` is not empty).
std::vector<int32_t> linear_out32(const Tensor& in, std::span<const int8_t> weights, int n_out,
                                  std::span<const int8_t> bias = {});
/// Fully connected requantised per output with requant_bn: a 1x1xn_out uint8 tensor.
Tensor linear_bn(const Tensor& in, std::span<const int8_t> weights, int n_out, std::span<const int64_t> k,
                 std::span<const int64_t> lambda, int shift, int bn_bits);

} // namespace gap8::ref
