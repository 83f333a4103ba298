#include "kernels/weights/synthetic.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "kernels/ref/image.h"
#include "kernels/ref/infer.h"
#include "kernels/ref/ops.h"

namespace gap8::weights {

namespace {

/// splitmix64: a fixed, portable sequence (std:: distributions are implementation-defined).
struct SplitMix64 {
    uint64_t state;
    uint64_t next() {
        uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
};

std::vector<int8_t> random_weights(uint64_t seed, size_t layer, int64_t n) {
    SplitMix64 rng{seed * 0x100000001B3ull + layer};
    std::vector<int8_t> w(static_cast<size_t>(n));
    for (int8_t& v : w)
        v = int8_t(int(rng.next() % 127) - 63);
    return w;
}

constexpr double kCentre = 128, kScale = 48;

/// k, lambda and the shift from the accumulators of one conv layer on the calibration input.
void calibrate(const std::vector<int32_t>& acc, int channels, net::LayerParams& p) {
    std::vector<double> mean(size_t(channels), 0), sq(size_t(channels), 0);
    const size_t pixels = acc.size() / size_t(channels);
    for (size_t i = 0; i < acc.size(); ++i) {
        mean[i % size_t(channels)] += acc[i];
        sq[i % size_t(channels)] += double(acc[i]) * acc[i];
    }
    std::vector<double> sd(static_cast<size_t>(channels));
    for (size_t c = 0; c < size_t(channels); ++c) {
        mean[c] /= double(pixels);
        sd[c] = std::sqrt(std::max(0.0, sq[c] / double(pixels) - mean[c] * mean[c]));
    }
    std::vector<double> sorted = sd;
    std::sort(sorted.begin(), sorted.end());
    const double median = std::max(1.0, sorted[sorted.size() / 2]);
    p.shift = std::clamp(9 + int(std::floor(std::log2(median))), 0, 40);
    const double one = std::ldexp(1.0, p.shift);
    p.k.resize(size_t(channels));
    p.lambda.resize(size_t(channels));
    for (size_t c = 0; c < size_t(channels); ++c) {
        p.k[c] = sd[c] > 0 ? std::llround(kScale * one / sd[c]) : 0;
        p.lambda[c] = std::llround(kCentre * one - double(p.k[c]) * mean[c]);
    }
}

} // namespace

net::NetParams synthetic_params(const net::Network& net, uint64_t seed, const ref::Tensor& calibration) {
    net::NetParams params;
    params.source = fmt::format("synthetic, seed {}", seed);
    std::vector<ref::Tensor> outs; // calibration outputs of each layer
    auto tensor_of = [&](int i) -> const ref::Tensor& {
        return i == net::kNetworkInput ? calibration : outs[size_t(i)];
    };
    for (size_t i = 0; i < net.layers.size(); ++i) {
        const net::Layer& l = net.layers[i];
        net::LayerParams p;
        p.weights = random_weights(seed, i, l.weights_bytes());
        if (l.op == net::Op::Conv) {
            // The accumulators calibrate k and lambda, then give the layer's output (ref::run_layer's
            // conv_bn_relu, without computing them a second time).
            ref::check_input(l, tensor_of(l.input));
            net::Shape os;
            const std::vector<int32_t> acc =
                ref::conv_acc(tensor_of(l.input), p.weights, {l.win, l.groups, l.out.c}, os);
            calibrate(acc, l.out.c, p);
            outs.push_back(ref::bn_relu(acc, os, p.k, p.lambda, p.shift, l.bn_bits));
            params.layers.push_back(std::move(p));
            continue;
        }
        if (l.op == net::Op::Add) {
            p.add_m1 = p.add_m2 = 32;
            p.shift = 6;
        }
        const ref::Tensor* b = l.op == net::Op::Add ? &tensor_of(l.input2) : nullptr;
        outs.push_back(ref::run_layer(l, p, tensor_of(l.input), b).out);
        params.layers.push_back(std::move(p));
    }
    return params;
}

net::NetParams synthetic_params(const net::Network& net, uint64_t seed) {
    return synthetic_params(net, seed, ref::synthetic_image());
}

} // namespace gap8::weights
