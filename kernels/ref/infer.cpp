#include "kernels/ref/infer.h"

#include <stdexcept>

#include <fmt/format.h>

#include "kernels/ref/ops.h"

namespace gap8::ref {

ActivationStats activation_stats(const Tensor& t) {
    if (t.data.empty()) return {};
    size_t zeros = 0, sat = 0;
    for (uint8_t v : t.data) {
        zeros += v == 0;
        sat += v == 255;
    }
    return {double(zeros) / double(t.data.size()), double(sat) / double(t.data.size())};
}

void check_params(const net::Layer& l, const net::LayerParams& p) {
    auto fail = [&](const char* what, size_t got, int64_t want) {
        throw std::invalid_argument(
            fmt::format("layer {} ({}): {} {} given, {} expected", l.name, l.dory_name, got, what, want));
    };
    if (int64_t(p.weights.size()) != l.weights_bytes())
        fail("weight bytes", p.weights.size(), l.weights_bytes());
    if (l.has_constants()) {
        if (int64_t(p.k.size()) != l.out.c) fail("k values", p.k.size(), l.out.c);
        if (int64_t(p.lambda.size()) != l.out.c) fail("lambda values", p.lambda.size(), l.out.c);
    }
    if (int64_t(p.bias.size()) != l.bias_bytes()) fail("bias bytes", p.bias.size(), l.bias_bytes());
    const int max_shift = l.bn_bits == 32 || l.op == net::Op::Add || l.op == net::Op::AvgPool ? 31 : 62;
    if (p.shift < 0 || p.shift > max_shift)
        throw std::invalid_argument(
            fmt::format("layer {}: shift {} out of 0..{}", l.name, p.shift, max_shift));
}

void check_input(const net::Layer& l, const Tensor& a) {
    if (!(a.shape == l.in))
        throw std::invalid_argument(fmt::format("layer {}: input is {}x{}x{}, expected {}x{}x{}", l.name,
                                                a.shape.h, a.shape.w, a.shape.c, l.in.h, l.in.w, l.in.c));
}

LayerResult run_layer(const net::Layer& l, const net::LayerParams& p, const Tensor& a, const Tensor* b) {
    check_input(l, a);
    LayerResult r;
    switch (l.op) {
    case net::Op::Conv:
        r.out = conv_bn_relu(a, p.weights, {l.win, l.groups, l.out.c}, p.k, p.lambda, p.shift, l.bn_bits);
        break;
    case net::Op::MaxPool: r.out = maxpool(a, l.win); break;
    case net::Op::AvgPool: r.out = avgpool(a, l.win, p.avg_mul, p.avg_add, p.shift); break;
    case net::Op::Add:
        if (!b) throw std::invalid_argument("layer " + l.name + ": add without a second operand");
        r.out = add(a, *b, p.add_m1, p.add_m2, p.shift);
        break;
    case net::Op::Linear:
        if (l.out_int32)
            r.raw = linear_out32(a, p.weights, l.out.c, p.bias);
        else
            r.out = linear_bn(a, p.weights, l.out.c, p.k, p.lambda, p.shift, l.bn_bits);
        break;
    }
    r.stats = activation_stats(r.out);
    return r;
}

InferResult infer(const net::Network& net, const net::NetParams& params, const Tensor& input) {
    if (params.layers.size() != net.layers.size())
        throw std::invalid_argument(fmt::format("{}: {} layers of parameters for {} layers", params.source,
                                                params.layers.size(), net.layers.size()));
    InferResult r;
    auto tensor_of = [&](int index) -> const Tensor& {
        return index == net::kNetworkInput ? input : r.layers[size_t(index)].out;
    };
    for (size_t i = 0; i < net.layers.size(); ++i) {
        const net::Layer& l = net.layers[i];
        check_params(l, params.layers[i]);
        const Tensor* b = l.op == net::Op::Add ? &tensor_of(l.input2) : nullptr;
        r.layers.push_back(run_layer(l, params.layers[i], tensor_of(l.input), b));
    }
    r.outputs = r.layers.back().raw;
    return r;
}

std::vector<DumpFile> layer_dump(const net::Network& net, const InferResult& r) {
    std::vector<DumpFile> files;
    std::string index;
    for (size_t i = 0; i < net.layers.size(); ++i) {
        const net::Layer& l = net.layers[i];
        const LayerResult& lr = r.layers[i];
        const bool raw = l.op == net::Op::Linear && l.out_int32;
        DumpFile f{fmt::format("{:02}_{}.{}", i, l.name, raw ? "i32" : "u8"), {}};
        if (raw) {
            for (int32_t v : lr.raw) {
                const uint32_t u = uint32_t(v);
                f.bytes += {char(u), char(u >> 8), char(u >> 16), char(u >> 24)};
            }
        } else {
            f.bytes.assign(reinterpret_cast<const char*>(lr.out.data.data()), lr.out.data.size());
        }
        index +=
            fmt::format("{} {} {} {} {} {} {}\n", i, l.name, l.dory_name, l.out.h, l.out.w, l.out.c, f.name);
        files.push_back(std::move(f));
    }
    files.push_back({"index.txt", index});
    return files;
}

} // namespace gap8::ref
