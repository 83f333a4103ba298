#include "kernels/ref/ops.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8::ref {

uint8_t requant_bn(int32_t acc, int64_t k, int64_t lambda, int shift, int bn_bits) {
    if (bn_bits == 32) {
        // int32 k * phi + lambda as the cores compute it: mul and add wrap modulo 2^32; sra uses shift & 31.
        const uint32_t u = uint32_t(k) * uint32_t(acc) + uint32_t(lambda);
        const int32_t v = int32_t(u) >> (shift & 31);
        return uint8_t(std::clamp<int32_t>(v, 0, 255));
    }
    // Signed >> is arithmetic in C++20; the product of an int64 k and an int32 acc cannot overflow for
    // the ranges the deployed constants take (|k| < 2^31, |acc| < 2^31 gives < 2^62).
    const int64_t v = (k * int64_t(acc) + lambda) >> shift;
    return uint8_t(std::clamp<int64_t>(v, 0, 255));
}

uint8_t requant_avg(uint32_t sum, uint32_t kk, int32_t mul, int32_t add, int shift) {
    if (mul == 0) return uint8_t(std::min<uint32_t>(sum / kk, 255));
    // pulp_nn_avgpool: (sum * lambda / kernel_size_tot + out_add) >> out_shift, sum unsigned.
    const int32_t v = int32_t(sum * uint32_t(mul) / kk + uint32_t(add)) >> (shift & 31);
    return uint8_t(std::clamp<int32_t>(v, 0, 255));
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
    const net::Window& wn = g.win;
    const size_t w_row = size_t(wn.kh) * wn.kw * cin_g;
    if (weights.size() != w_row * g.out_c)
        throw std::invalid_argument(
            fmt::format("conv: {} weight bytes given, {} expected", weights.size(), w_row * g.out_c));
    out_shape = {net::window_out(s.h, wn.kh, wn.sh, wn.pt, wn.pb),
                 net::window_out(s.w, wn.kw, wn.sw, wn.pl, wn.pr), g.out_c};
    std::vector<int32_t> acc(size_t(out_shape.elements()), 0);
    // Each output pixel's window, one group at a time, is copied into `patch` in the weights' order
    // [kh][kw][cin_g] with the padded positions 0; each output channel is then one contiguous dot product
    // of w_row terms (a padded position adds 0 * w = 0, so the sums are those of the window's terms).
    std::vector<int16_t> patch(w_row); // int16: the products widen to int32 sums (pmaddwd)
    for (int oy = 0; oy < out_shape.h; ++oy)
        for (int ox = 0; ox < out_shape.w; ++ox) {
            int32_t* out = &acc[(size_t(oy) * out_shape.w + ox) * g.out_c];
            for (int group = 0; group < g.groups; ++group) {
                int16_t* dst = patch.data();
                for (int ky = 0; ky < wn.kh; ++ky) {
                    const int iy = oy * wn.sh - wn.pt + ky;
                    for (int kx = 0; kx < wn.kw; ++kx, dst += cin_g) {
                        const int ix = ox * wn.sw - wn.pl + kx;
                        if (iy < 0 || iy >= s.h || ix < 0 || ix >= s.w) { // zero padding
                            std::fill_n(dst, cin_g, int16_t{0});
                            continue;
                        }
                        const uint8_t* px = &in.data[(size_t(iy) * s.w + ix) * s.c + size_t(group) * cin_g];
                        std::copy_n(px, cin_g, dst);
                    }
                }
                for (int oc = group * cout_g; oc < (group + 1) * cout_g; ++oc) {
                    const int8_t* w = &weights[size_t(oc) * w_row];
                    int32_t sum = 0;
                    for (size_t i = 0; i < w_row; ++i)
                        sum += int32_t(patch[i]) * int32_t(w[i]);
                    out[oc] = sum;
                }
            }
        }
    return acc;
}

Tensor bn_relu(const std::vector<int32_t>& acc, const net::Shape& shape, std::span<const int64_t> k,
               std::span<const int64_t> lambda, int shift, int bn_bits) {
    if (k.size() != size_t(shape.c) || lambda.size() != size_t(shape.c))
        throw std::invalid_argument(fmt::format("conv: {} k and {} lambda given for {} output channels",
                                                k.size(), lambda.size(), shape.c));
    Tensor out(shape);
    for (size_t i = 0; i < acc.size(); ++i) {
        const size_t c = i % size_t(shape.c);
        out.data[i] = requant_bn(acc[i], k[c], lambda[c], shift, bn_bits);
    }
    return out;
}

Tensor conv_bn_relu(const Tensor& in, std::span<const int8_t> weights, const ConvGeom& g,
                    std::span<const int64_t> k, std::span<const int64_t> lambda, int shift, int bn_bits) {
    if (k.size() != size_t(g.out_c) || lambda.size() != size_t(g.out_c))
        throw std::invalid_argument(fmt::format("conv: {} k and {} lambda given for {} output channels",
                                                k.size(), lambda.size(), g.out_c));
    net::Shape os;
    const std::vector<int32_t> acc = conv_acc(in, weights, g, os);
    return bn_relu(acc, os, k, lambda, shift, bn_bits);
}

namespace {

/// Calls f(oy, ox, c, iy0, iy1, ix0, ix1) for every output with the window clamped to the input.
template <class F>
Tensor pool(const Tensor& in, const net::Window& w, F f) {
    const net::Shape s = in.shape;
    Tensor out(
        {net::window_out(s.h, w.kh, w.sh, w.pt, w.pb), net::window_out(s.w, w.kw, w.sw, w.pl, w.pr), s.c});
    for (int oy = 0; oy < out.shape.h; ++oy)
        for (int ox = 0; ox < out.shape.w; ++ox) {
            const int y0 = std::max(0, oy * w.sh - w.pt), y1 = std::min(s.h, oy * w.sh - w.pt + w.kh);
            const int x0 = std::max(0, ox * w.sw - w.pl), x1 = std::min(s.w, ox * w.sw - w.pl + w.kw);
            for (int c = 0; c < s.c; ++c)
                out.at(oy, ox, c) = f(y0, y1, x0, x1, c);
        }
    return out;
}

} // namespace

Tensor maxpool(const Tensor& in, const net::Window& win) {
    return pool(in, win, [&](int y0, int y1, int x0, int x1, int c) {
        uint8_t m = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                m = std::max(m, in.at(y, x, c));
        return m;
    });
}

Tensor avgpool(const Tensor& in, const net::Window& win, int32_t mul, int32_t add, int shift) {
    const uint32_t kk = uint32_t(win.kh * win.kw);
    return pool(in, win, [&](int y0, int y1, int x0, int x1, int c) {
        uint32_t sum = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                sum += in.at(y, x, c);
        return requant_avg(sum, kk, mul, add, shift);
    });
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

std::vector<int32_t> linear_out32(const Tensor& in, std::span<const int8_t> weights, int n_out,
                                  std::span<const int8_t> bias) {
    const size_t n_in = in.data.size();
    if (weights.size() != n_in * size_t(n_out))
        throw std::invalid_argument(
            fmt::format("linear: {} weight bytes given, {} expected", weights.size(), n_in * size_t(n_out)));
    if (!bias.empty() && bias.size() != size_t(n_out))
        throw std::invalid_argument(
            fmt::format("linear: {} bias bytes given, {} expected", bias.size(), n_out));
    std::vector<int32_t> out(size_t(n_out), 0);
    for (int o = 0; o < n_out; ++o) {
        if (!bias.empty()) out[size_t(o)] = bias[size_t(o)];
        for (size_t i = 0; i < n_in; ++i)
            out[size_t(o)] += int32_t(in.data[i]) * int32_t(weights[size_t(o) * n_in + i]);
    }
    return out;
}

Tensor linear_bn(const Tensor& in, std::span<const int8_t> weights, int n_out, std::span<const int64_t> k,
                 std::span<const int64_t> lambda, int shift, int bn_bits) {
    if (k.size() != size_t(n_out) || lambda.size() != size_t(n_out))
        throw std::invalid_argument(
            fmt::format("linear: {} k and {} lambda given for {} outputs", k.size(), lambda.size(), n_out));
    const std::vector<int32_t> acc = linear_out32(in, weights, n_out);
    Tensor out({1, 1, n_out});
    for (int o = 0; o < n_out; ++o)
        out.data[size_t(o)] = requant_bn(acc[size_t(o)], k[size_t(o)], lambda[size_t(o)], shift, bn_bits);
    return out;
}

} // namespace gap8::ref
