#pragma once
// Deterministic pseudo-random parameters for any network of the family, calibrated so that activations
// stay alive (neither all 0 nor all 255) through every layer.
#include <cstdint>

#include "kernels/net/layer_params.h"
#include "kernels/net/network.h"
#include "kernels/ref/tensor.h"

namespace gap8::weights {

/// int8 weights uniform in [-63, 63] (7-bit, as quantize.py asks) from splitmix64(seed, layer); then, layer
/// by layer on `calibration`, per output channel the accumulator mean m and standard deviation s give k =
/// round(48 * 2^d / s) and lambda = round(128 * 2^d - k * m): out ~ 128 + 48 * (acc - m) / s, so about 0.4 %
/// of a Gaussian channel clips at each end. d = 9 + floor(log2(median s)) keeps k near 2^15, like the
/// deployed constants. Adds use m1 = m2 = 32, d = 6 ((a + b) / 2, as PULP-Dronet v3). A channel with s = 0
/// gets k = 0 (constant output 128).
net::NetParams synthetic_params(const net::Network& net, uint64_t seed, const ref::Tensor& calibration);
/// The same, calibrated on ref::synthetic_image().
net::NetParams synthetic_params(const net::Network& net, uint64_t seed);

} // namespace gap8::weights
