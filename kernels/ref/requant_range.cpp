#include "kernels/ref/requant_range.h"

#include <fmt/format.h>

namespace gap8::ref {

namespace {

using i128 = __int128;

constexpr i128 kInt64Min = INT64_MIN, kInt64Max = INT64_MAX;
constexpr i128 kInt32Min = INT32_MIN, kInt32Max = INT32_MAX;

std::string text(i128 v) {
    if (v >= kInt64Min && v <= kInt64Max) return fmt::format("{}", int64_t(v));
    // Beyond int64: k (< 2^63) x acc (< 2^31) + lambda stays below 2^95, and a double shows its size.
    return fmt::format("{:.4g}", double(v));
}

} // namespace

AccRange acc_range(std::span<const int8_t> channel_weights) {
    AccRange r;
    for (int8_t w : channel_weights)
        (w < 0 ? r.lo : r.hi) += 255 * int64_t(w);
    return r;
}

std::string requant_bn_problem(AccRange acc, int64_t k, int64_t lambda, int shift, int bn_bits) {
    for (int64_t a : {acc.lo, acc.hi})
        if (a < INT32_MIN || a > INT32_MAX)
            return fmt::format("the accumulator reaches {} for an input of 255s and 0s, beyond the int32 the "
                               "kernels and ref add in",
                               a);
    if (bn_bits == 32) return {}; // the cores and ref wrap k x acc + lambda in 32 bits alike
    if (shift < 0 || shift > 63) return fmt::format("shift {} is not 0 ... 63", shift);
    for (int64_t a : {acc.lo, acc.hi}) {
        const i128 x = i128(k) * a + lambda;
        if (x < kInt64Min || x > kInt64Max)
            return fmt::format(
                "k x acc + lambda reaches {} at acc = {}, beyond the int64 the kernels and ref "
                "compute it in",
                text(x), a);
        const i128 y = x >> shift; // arithmetic: floor, as the kernels' sra
        if (y < kInt32Min || y > kInt32Max)
            return fmt::format(
                "(k x acc + lambda) >> {} reaches {} at acc = {}, beyond the int32 whose low 32 "
                "bits the kernels clip (ref clips the whole value)",
                shift, text(y), a);
    }
    return {};
}

std::string requant_layer_problem(const net::Layer& l, const net::LayerParams& p) {
    if (!l.has_constants() || l.out.c <= 0) return {};
    const size_t per_channel = p.weights.size() / size_t(l.out.c);
    for (size_t c = 0; c < size_t(l.out.c) && c < p.k.size() && c < p.lambda.size(); ++c) {
        const std::span<const int8_t> w(p.weights.data() + c * per_channel, per_channel);
        const std::string why = requant_bn_problem(acc_range(w), p.k[c], p.lambda[c], p.shift, l.bn_bits);
        if (!why.empty()) return fmt::format("channel {}: k {}, lambda {}: {}", c, p.k[c], p.lambda[c], why);
    }
    return {};
}

} // namespace gap8::ref
