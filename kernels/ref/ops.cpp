#include "kernels/ref/ops.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8::ref {

uint8_t requant_bn(int32_t acc, int64_t k, int64_t lambda, int shift) {
    // Signed >> is arithmetic in C++20; the product of an int64 k and an int32 acc cannot overflow for
    // the ranges the deployed constants take (|k| < 2^31, |acc| < 2^31 gives < 2^62).
    const int64_t v = (k * int64_t(acc) + lambda) >> shift;
    return uint8_t(std::clamp<int64_t>(v, 0, 255));
}

uint8_t requant_add(uint8_t a, uint8_t b, int32_t m1, int32_t m2, int shift) {
    const int32_t v = (int32_t(a) * m1 + int32_t(b) * m2) >> shift;
    return uint8_t(std::clamp<int32_t>(v, 0, 255));
}

std::vector<int32_t> conv_acc(const Tensor& in, std::span<const int8_t> weights, const ConvGeom& g,
                              net::Shape& out_shape) {
    const net::Shape s = in.shape;
    if (g.groups < 1 || s.c % g.groups || g.out_c % g.groups)
        throw std::invalid_argument(fmt::format(
            "conv: {} input / {} output channels not divisible into {} groups", s.c, g.out_c, g.groups));
    const int cin_g = s.c / g.groups, cout_g = g.out_c / g.groups;
    const size_t w_row = size_t(g.kernel) * g.kernel * cin_g;
    if (weights.size() != w_row * g.out_c)
        throw std::invalid_argument(
            fmt::format("conv: {} weight bytes given, {} expected", weights.size(), w_row * g.out_c));
    out_shape = {(s.h + 2 * g.pad - g.kernel) / g.stride + 1, (s.w + 2 * g.pad - g.kernel) / g.stride + 1,
                 g.out_c};
    std::vector<int32_t> acc(size_t(out_shape.elements()), 0);
    for (int oy = 0; oy < out_shape.h; ++oy)
        for (int ox = 0; ox < out_shape.w; ++ox) {
            int32_t* out = &acc[(size_t(oy) * out_shape.w + ox) * g.out_c];
            for (int ky = 0; ky < g.kernel; ++ky) {
                const int iy = oy * g.stride - g.pad + ky;
                if (iy < 0 || iy >= s.h) continue; // zero padding
                for (int kx = 0; kx < g.kernel; ++kx) {
                    const int ix = ox * g.stride - g.pad + kx;
                    if (ix < 0 || ix >= s.w) continue;
                    const uint8_t* px = &in.data[(size_t(iy) * s.w + ix) * s.c];
                    for (int oc = 0; oc < g.out_c; ++oc) {
                        const int group = oc / cout_g;
                        const int8_t* w = &weights[oc * w_row + (size_t(ky) * g.kernel + kx) * cin_g];
                        const uint8_t* a = px + group * cin_g;
                        int32_t sum = 0;
                        for (int ic = 0; ic < cin_g; ++ic)
                            sum += int32_t(a[ic]) * int32_t(w[ic]);
                        out[oc] += sum;
                    }
                }
            }
        }
    return acc;
}

Tensor conv_bn_relu(const Tensor& in, std::span<const int8_t> weights, const ConvGeom& g,
                    std::span<const int64_t> k, std::span<const int64_t> lambda, int shift) {
    if (k.size() != size_t(g.out_c) || lambda.size() != size_t(g.out_c))
        throw std::invalid_argument(fmt::format("conv: {} k and {} lambda given for {} output channels",
                                                k.size(), lambda.size(), g.out_c));
    net::Shape os;
    std::vector<int32_t> acc = conv_acc(in, weights, g, os);
    Tensor out(os);
    for (size_t i = 0; i < acc.size(); ++i) {
        const size_t c = i % size_t(os.c);
        out.data[i] = requant_bn(acc[i], k[c], lambda[c], shift);
    }
    return out;
}

Tensor maxpool(const Tensor& in, int kernel, int stride) {
    const net::Shape s = in.shape;
    Tensor out({(s.h - kernel) / stride + 1, (s.w - kernel) / stride + 1, s.c});
    for (int oy = 0; oy < out.shape.h; ++oy)
        for (int ox = 0; ox < out.shape.w; ++ox)
            for (int c = 0; c < s.c; ++c) {
                uint8_t m = 0;
                for (int ky = 0; ky < kernel; ++ky)
                    for (int kx = 0; kx < kernel; ++kx)
                        m = std::max(m, in.at(oy * stride + ky, ox * stride + kx, c));
                out.at(oy, ox, c) = m;
            }
    return out;
}

Tensor add(const Tensor& a, const Tensor& b, int32_t m1, int32_t m2, int shift) {
    if (!(a.shape == b.shape))
        throw std::invalid_argument(fmt::format("add: operand shapes {}x{}x{} and {}x{}x{} differ", a.shape.h,
                                                a.shape.w, a.shape.c, b.shape.h, b.shape.w, b.shape.c));
    Tensor out(a.shape);
    for (size_t i = 0; i < a.data.size(); ++i)
        out.data[i] = requant_add(a.data[i], b.data[i], m1, m2, shift);
    return out;
}

std::vector<int32_t> linear_out32(const Tensor& in, std::span<const int8_t> weights, int n_out) {
    const size_t n_in = in.data.size();
    if (weights.size() != n_in * size_t(n_out))
        throw std::invalid_argument(
            fmt::format("linear: {} weight bytes given, {} expected", weights.size(), n_in * size_t(n_out)));
    std::vector<int32_t> out(size_t(n_out), 0);
    for (int o = 0; o < n_out; ++o)
        for (size_t i = 0; i < n_in; ++i)
            out[size_t(o)] += int32_t(in.data[i]) * int32_t(weights[size_t(o) * n_in + i]);
    return out;
}

} // namespace gap8::ref
