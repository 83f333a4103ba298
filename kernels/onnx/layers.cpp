// The nodes folded into DORY's layers: the window and its Pad, the requantisation pattern, conv, pools,
// linear, the requantised add, and what is left to the host.
#include "kernels/onnx/importer.h"
#include "kernels/ref/requant_range.h"

namespace gap8::onnx_import::detail {

void Importer::window(int i, const Value& in, net::Window& w, int kh, int kw) {
    w.kh = kh, w.kw = kw;
    const auto s = attr_ints(i, "strides");
    if (!s.empty() && s.size() != 2) fail_node(i, "strides: two values expected");
    w.sh = s.empty() ? 1 : int(std::clamp<int64_t>(s[0], 0, kMaxDim));
    w.sw = s.empty() ? 1 : int(std::clamp<int64_t>(s[1], 0, kMaxDim));
    if (w.sh < 1 || w.sw < 1) fail_node(i, "strides must be at least 1");
    const auto p = attr_ints(i, "pads");
    if (!p.empty() && p.size() != 4) fail_node(i, "pads: four values expected");
    for (int64_t x : p)
        if (x < 0 || x > kMaxDim) fail_node(i, fmt::format("pad {} out of 0..{}", x, kMaxDim));
    const auto d = attr_ints(i, "dilations");
    for (int64_t x : d)
        if (x != 1) fail_node(i, "dilations other than 1 are not supported");
    if (const auto* a = attr(i, "auto_pad"); a && a->s() != "NOTSET" && a->s() != "VALID")
        fail_node(i, fmt::format("auto_pad {} is not supported (explicit pads only)", a->s()));
    if (attr_int(i, "ceil_mode", 0) != 0) fail_node(i, "ceil_mode 1 is not supported");
    // ONNX pads [top, left, bottom, right], plus the zero pads of Pad nodes before this one.
    w.pt = int(p.empty() ? 0 : p[0]) + in.pt, w.pl = int(p.empty() ? 0 : p[1]) + in.pl;
    w.pb = int(p.empty() ? 0 : p[2]) + in.pb, w.pr = int(p.empty() ? 0 : p[3]) + in.pr;
    if (w.pt > kMaxDim || w.pb > kMaxDim || w.pl > kMaxDim || w.pr > kMaxDim)
        fail_node(i, "padding too large");
    if (kh < 1 || kw < 1 || kh > kMaxDim || kw > kMaxDim)
        fail_node(i, fmt::format("kernel {}x{} out of 1..{}", kh, kw, kMaxDim));
    if (in.shape.h + w.pt + w.pb < kh || in.shape.w + w.pl + w.pr < kw)
        fail_node(i, fmt::format("kernel {}x{} larger than the padded input {}x{}", kh, kw,
                                 in.shape.h + w.pt + w.pb, in.shape.w + w.pl + w.pr));
}

int Importer::add_layer(net::Layer l, net::LayerParams p, int i) {
    const int index = int(m_.net.layers.size());
    if (index >= kMaxLayers) fail_node(i, fmt::format("more than {} layers", kMaxLayers));
    if (l.out.elements() > kMaxTensorElements)
        fail_node(i, fmt::format("output {}x{}x{}: more than {} elements", l.out.h, l.out.w, l.out.c,
                                 kMaxTensorElements));
    weight_bytes_ += int64_t(p.weights.size());
    if (weight_bytes_ > kMaxWeightBytes) fail_node(i, fmt::format("weights above {} bytes", kMaxWeightBytes));
    const char* dory = "";
    switch (l.op) {
    case net::Op::Conv: dory = l.depthwise() ? "ConvDWBNRelu" : "ConvBNRelu"; break;
    case net::Op::MaxPool: dory = "MaxPool"; break;
    case net::Op::AvgPool: dory = "AvgPool"; break;
    case net::Op::Add: dory = "AddRelu"; break;
    case net::Op::Linear: dory = "MatMul"; break;
    }
    l.dory_name = fmt::format("{}{}", dory, index);
    if (l.name.empty()) l.name = fmt::format("{}{}", net::op_name(l.op), index);
    l.bn_bits = opt_.bn_bits;
    if (l.has_constants() && opt_.bn_bits == 32)
        for (size_t c = 0; c < p.k.size(); ++c)
            for (int64_t v : {p.k[c], p.lambda[c]})
                if (v < std::numeric_limits<int32_t>::min() || v > std::numeric_limits<int32_t>::max())
                    fail(fmt::format(
                        "layer {} ({}): constant {} of channel {} does not fit int32 (bn_bits 32)",
                        l.dory_name, l.name, v, c));
    if (const std::string why = ref::requant_layer_problem(l, p); !why.empty())
        fail(fmt::format("layer {} ({}): {}; {}", l.dory_name, l.name, why, ref::kRequantRangeHint));
    m_.net.layers.push_back(std::move(l));
    m_.params.layers.push_back(std::move(p));
    return index;
}

std::string layer_name(const std::string& weight) {
    const size_t dot = weight.find_last_of('.');
    return dot == std::string::npos || dot == 0 ? std::string() : weight.substr(0, dot);
}

void Importer::requant(int i, std::string t, int channels, net::Layer& l, net::LayerParams& p,
                       const std::vector<int64_t>& bias) {
    // BN: Mul(kappa) Add(lambda) [Mul(outmul)] Div(2^d) [Floor] Clip; ReLU: Mul(outmul) Div(2^d) [Floor]
    // Clip.
    int j = next_node(i, t);
    if (j < 0 || node(j).op_type() != "Mul")
        fail_pattern(j < 0 ? i : j,
                     "expected the requantisation Mul after " + std::string(net::op_name(l.op)));
    std::vector<int64_t> kappa = per_channel(j, const_operand(j, t), channels, "kappa");
    std::vector<int64_t> lambda(size_t(channels), 0), outmul(size_t(channels), 1);
    j = next_node(j, t);
    if (j >= 0 && node(j).op_type() == "Add") {
        lambda = per_channel(j, const_operand(j, t), channels, "lambda");
        j = next_node(j, t);
        if (j >= 0 && node(j).op_type() == "Mul") { // NEMO; without it (Quantlab's RequantShift) outmul is 1
            outmul = per_channel(j, const_operand(j, t), channels, "output multiplier");
            j = next_node(j, t);
        }
    } else {
        outmul = kappa;
        kappa.assign(size_t(channels), 1);
    }
    if (j < 0 || node(j).op_type() != "Div")
        fail_pattern(j < 0 ? i : j, "expected Div(2^d) in the requantisation");
    p.shift = shift_of(j, const_operand(j, t));
    const int div = j;
    j = next_node(j, t);
    if (j >= 0 && node(j).op_type() == "Floor") {
        if (node(j).output_size() != 1) fail_node(j, "expected one output");
        t = node(j).output(0);
        j = next_node(j, t);
    }
    if (j < 0 || node(j).op_type() != "Clip")
        fail_pattern(j < 0 ? div : j, "expected Clip(0, 255) after Div(2^d)");
    const double lo = clip_bound(j, "min", 1), hi = clip_bound(j, "max", 2);
    const auto& cn = node(j);
    if (lo != 0 || hi != 255)
        fail_pattern(j, fmt::format("Clip({}, {}): only Clip(0, 255) (uint8 outputs)", lo, hi));
    if (cn.output_size() != 1) fail_node(j, "expected one output");
    p.k.resize(size_t(channels));
    p.lambda.resize(size_t(channels));
    for (size_t c = 0; c < size_t(channels); ++c) {
        // k*(acc + b) + lambda, times outmul: k = kappa*outmul, lambda' = (lambda + kappa*b)*outmul.
        int64_t kb = 0, lb = 0, k = 0, lam = 0;
        const int64_t b = bias.empty() ? 0 : bias[c];
        if (__builtin_mul_overflow(kappa[c], outmul[c], &k) || __builtin_mul_overflow(kappa[c], b, &kb) ||
            __builtin_add_overflow(lambda[c], kb, &lb) || __builtin_mul_overflow(lb, outmul[c], &lam))
            fail_node(i, fmt::format("channel {}: the folded constants overflow 64 bits", c));
        p.k[c] = k, p.lambda[c] = lam;
    }
    Value v;
    v.layer = add_layer(l, p, i);
    v.shape = m_.net.layers.back().out;
    values_[cn.output(0)] = v;
}

void Importer::conv(int i) {
    const auto& n = node(i);
    if (n.input_size() < 2 || n.output_size() != 1)
        fail_node(i, "expected input, weights [, bias] and one output");
    const Value in = value_of(i, n.input(0));
    if (in.raw || in.flat) fail_node(i, "its input is not a uint8 activation map");
    const Const* w = konst(n.input(1));
    if (!w) fail_node(i, fmt::format("weights '{}' are not an initializer", n.input(1)));
    if (w->dims.size() != 4)
        fail_node(i, fmt::format("weights '{}' have {} dimensions, 4 expected", n.input(1), w->dims.size()));
    const int cout = int(w->dims[0]), cg = int(w->dims[1]), kh = int(w->dims[2]), kw = int(w->dims[3]);
    if (const auto ks = attr_ints(i, "kernel_shape");
        !ks.empty() && (ks.size() != 2 || ks[0] != kh || ks[1] != kw))
        fail_node(i, "kernel_shape differs from the weights' shape");
    const int64_t group = attr_int(i, "group", 1);
    net::Layer l;
    l.op = net::Op::Conv;
    l.name = layer_name(n.input(1));
    l.in = in.shape;
    l.input = in.layer;
    if (group == 1) {
        if (cg != in.shape.c)
            fail_node(i, fmt::format("weights '{}' have {} input channels, the input has {}", n.input(1), cg,
                                     in.shape.c));
    } else if (group == in.shape.c && group == cout && cg == 1) {
        l.groups = int(group);
    } else {
        fail_node(i,
                  fmt::format("group {} with {} input and {} output channels: only 1 or depthwise (group = "
                              "Cin = Cout)",
                              group, in.shape.c, cout));
    }
    window(i, in, l.win, kh, kw);
    l.out = {net::window_out(in.shape.h, kh, l.win.sh, l.win.pt, l.win.pb),
             net::window_out(in.shape.w, kw, l.win.sw, l.win.pl, l.win.pr), cout};
    net::LayerParams p;
    p.weights.resize(size_t(w->elements()));
    // ONNX [Cout][Cin/g][kh][kw] -> ours [Cout][kh][kw][Cin/g].
    for (int o = 0; o < cout; ++o)
        for (int c = 0; c < cg; ++c)
            for (int y = 0; y < kh; ++y)
                for (int x = 0; x < kw; ++x) {
                    const int64_t v = w->v[size_t(((int64_t(o) * cg + c) * kh + y) * kw + x)];
                    if (v < -128 || v > 127)
                        fail_node(i, fmt::format("weight {} of '{}' does not fit int8", v, n.input(1)));
                    p.weights[size_t(((int64_t(o) * kh + y) * kw + x) * cg + c)] = int8_t(v);
                }
    std::vector<int64_t> bias;
    if (n.input_size() >= 3 && !n.input(2).empty()) {
        const Const* b = konst(n.input(2));
        if (!b) fail_node(i, fmt::format("bias '{}' is not an initializer", n.input(2)));
        if (b->elements() != cout)
            fail_node(
                i, fmt::format("bias '{}' has {} values for {} channels", n.input(2), b->elements(), cout));
        bias = b->v;
    }
    requant(i, n.output(0), cout, l, p, bias);
}

void Importer::pool(int i, bool max) {
    const auto& n = node(i);
    if (n.input_size() != 1 || n.output_size() != 1) fail_node(i, "expected one input and one output");
    const Value in = value_of(i, n.input(0));
    if (in.raw || in.flat) fail_node(i, "its input is not a uint8 activation map");
    net::Layer l;
    l.op = max ? net::Op::MaxPool : net::Op::AvgPool;
    l.in = in.shape;
    l.input = in.layer;
    const bool global = n.op_type() == "GlobalAveragePool";
    const auto ks = attr_ints(i, "kernel_shape");
    if (!global && ks.size() != 2) fail_node(i, "kernel_shape: two values expected");
    if (!max && !global && attr_int(i, "count_include_pad", 0) == 0) {
        const auto p = attr_ints(i, "pads");
        for (int64_t x : p)
            if (x != 0) fail_node(i, "pads with count_include_pad 0: PULP-NN divides by the kernel size");
    }
    if (max && attr_int(i, "storage_order", 0) != 0) fail_node(i, "storage_order 1 is not supported");
    if (global) {
        if (in.padded()) fail_node(i, "a Pad before a global pool is not supported");
        window(i, in, l.win, in.shape.h, in.shape.w);
    } else {
        window(i, in, l.win, int(std::clamp<int64_t>(ks[0], 0, kMaxDim + 1)),
               int(std::clamp<int64_t>(ks[1], 0, kMaxDim + 1)));
    }
    l.out = {net::window_out(in.shape.h, l.win.kh, l.win.sh, l.win.pt, l.win.pb),
             net::window_out(in.shape.w, l.win.kw, l.win.sw, l.win.pl, l.win.pr), in.shape.c};
    net::LayerParams p;
    std::string t = n.output(0);
    if (!max) {
        // Mul(s)... [Div(2^d)] Floor: avg_mul = the product of the Muls; or Floor alone: a plain average.
        int j = next_node(i, t);
        int64_t mul = 1;
        bool any = false;
        while (j >= 0 && node(j).op_type() == "Mul") {
            const int64_t s = scalar(j, const_operand(j, t), "multiplier");
            if (__builtin_mul_overflow(mul, s, &mul) || mul < 1 || mul > std::numeric_limits<int32_t>::max())
                fail_node(j, "the pool's multiplier is out of 1..2^31-1");
            any = true;
            j = next_node(j, t);
        }
        if (j >= 0 && node(j).op_type() == "Div") {
            p.shift = shift_of(j, const_operand(j, t));
            any = true;
            j = next_node(j, t);
        }
        if (j < 0 || node(j).op_type() != "Floor")
            fail_pattern(j < 0 ? i : j, "expected Floor after the average pool");
        if (node(j).output_size() != 1) fail_node(j, "expected one output");
        t = node(j).output(0);
        p.avg_mul = any ? int32_t(mul) : 0;
    }
    Value v;
    v.layer = add_layer(l, p, i);
    v.shape = m_.net.layers.back().out;
    values_[t] = v;
}

void Importer::linear(int i) {
    const auto& n = node(i);
    const bool gemm = n.op_type() == "Gemm";
    if (n.input_size() < 2 || n.output_size() != 1)
        fail_node(i, "expected input, weights [, bias] and one output");
    const Value in = value_of(i, n.input(0));
    if (in.raw) fail_node(i, "its input is the raw int32 output of a Linear");
    if (!in.flat && (in.shape.h != 1 || in.shape.w != 1))
        fail_node(i, "its input is not flattened (Flatten)");
    if (in.padded()) fail_node(i, "a Pad before a Linear");
    const Const* w = konst(n.input(1));
    if (!w) fail_node(i, fmt::format("weights '{}' are not an initializer", n.input(1)));
    if (w->dims.size() != 2)
        fail_node(i, fmt::format("weights '{}' have {} dimensions, 2 expected", n.input(1), w->dims.size()));
    if (gemm) {
        if (attr_int(i, "transA", 0) != 0) fail_node(i, "transA 1 is not supported");
        const auto* a = attr(i, "alpha");
        const auto* b = attr(i, "beta");
        if ((a && a->f() != 1.0f) || (b && b->f() != 1.0f)) fail_node(i, "alpha and beta must be 1");
    }
    const bool trans = gemm && attr_int(i, "transB", 0) != 0; // W [Nout][Nin]; else [Nin][Nout]
    const int64_t nin = trans ? w->dims[1] : w->dims[0], nout = trans ? w->dims[0] : w->dims[1];
    if (nin != in.shape.elements())
        fail_node(i, fmt::format("weights '{}' take {} inputs, the flattened input {}x{}x{} has {}",
                                 n.input(1), nin, in.shape.c, in.shape.h, in.shape.w, in.shape.elements()));
    net::Layer l;
    l.op = net::Op::Linear;
    l.name = layer_name(n.input(1));
    l.in = in.shape;
    l.input = in.layer;
    l.out = {1, 1, int(nout)};
    net::LayerParams p;
    p.weights.resize(size_t(w->elements()));
    const int64_t H = in.shape.h, W = in.shape.w, C = in.shape.c;
    for (int64_t o = 0; o < nout; ++o)
        for (int64_t c = 0; c < C; ++c)
            for (int64_t y = 0; y < H; ++y)
                for (int64_t x = 0; x < W; ++x) {
                    const int64_t f = (c * H + y) * W + x; // ONNX's NCHW flatten
                    const int64_t v = w->v[size_t(trans ? o * nin + f : f * nout + o)];
                    if (v < -128 || v > 127)
                        fail_node(i, fmt::format("weight {} of '{}' does not fit int8", v, n.input(1)));
                    p.weights[size_t(o * nin + (y * W + x) * C + c)] = int8_t(v); // ours: HWC
                }
    std::vector<int64_t> bias;
    if (gemm && n.input_size() >= 3 && !n.input(2).empty()) {
        const Const* b = konst(n.input(2));
        if (!b) fail_node(i, fmt::format("bias '{}' is not an initializer", n.input(2)));
        bias = per_channel(i, *b, int(nout), "bias");
    }
    std::string t = n.output(0);
    auto c = consumers_.find(t);
    int j = c != consumers_.end() && c->second.size() == 1 ? c->second[0] : -1;
    while (j >= 0 && node(j).op_type() == "Cast" && node(j).output_size() == 1) {
        auto c2 = consumers_.find(node(j).output(0));
        j = c2 != consumers_.end() && c2->second.size() == 1 ? c2->second[0] : -1;
    }
    if (j >= 0 && node(j).op_type() == "Mul") {
        l.out_int32 = false;
        requant(i, t, int(nout), l, p, bias);
        return;
    }
    l.out_int32 = true;
    l.bias = !bias.empty();
    for (int64_t b : bias) {
        if (b < -128 || b > 127)
            fail_node(i, fmt::format("bias {} of '{}' does not fit int8", b, n.input(2)));
        p.bias.push_back(int8_t(b));
    }
    Value v;
    v.layer = add_layer(l, p, i);
    v.shape = l.out;
    v.raw = true;
    values_[t] = v;
}

void Importer::qadd(int i) {
    // Mul(a, m1), Mul(b, m2), Add, Div(2^d) [Floor] [Clip(0, 255)].
    const auto& n = node(i);
    if (n.input_size() != 2 || n.output_size() != 1) fail_node(i, "expected two inputs and one output");
    Value ops[2];
    int64_t m[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        auto pi = producer_.find(n.input(k));
        const int pj = pi == producer_.end() || pi->second >= i ? -1 : pi->second;
        if (pj < 0 || node(pj).op_type() != "Mul" || node(pj).input_size() != 2)
            fail_node(i, fmt::format("operand '{}' is not a Mul(activation, m): not a requantised add",
                                     n.input(k)));
        const auto& mn = node(pj);
        const int a = konst(mn.input(0)) ? 1 : 0;
        const Const* c = konst(mn.input(1 - a));
        if (!c) fail_node(pj, "neither operand is a constant");
        m[k] = scalar(pj, *c, "add multiplier");
        ops[k] = value_of(pj, mn.input(a));
        if (ops[k].raw || ops[k].flat || ops[k].padded())
            fail_node(pj, "its input is not a uint8 activation map");
        if (m[k] < std::numeric_limits<int32_t>::min() || m[k] > std::numeric_limits<int32_t>::max())
            fail_node(pj, fmt::format("multiplier {} does not fit int32", m[k]));
        done_[size_t(pj)] = true;
    }
    if (!(ops[0].shape == ops[1].shape))
        fail_node(i, fmt::format("operands {}x{}x{} and {}x{}x{} differ", ops[0].shape.h, ops[0].shape.w,
                                 ops[0].shape.c, ops[1].shape.h, ops[1].shape.w, ops[1].shape.c));
    net::Layer l;
    l.op = net::Op::Add;
    l.in = l.out = ops[0].shape;
    l.input = ops[0].layer;
    l.input2 = ops[1].layer;
    net::LayerParams p;
    p.add_m1 = int32_t(m[0]), p.add_m2 = int32_t(m[1]);
    std::string t = n.output(0);
    int j = next_node(i, t);
    if (j < 0 || node(j).op_type() != "Div") fail_pattern(j < 0 ? i : j, "expected Div(2^d) after the Add");
    p.shift = shift_of(j, const_operand(j, t));
    for (const char* op : {"Floor", "Clip"}) {
        auto c = consumers_.find(t);
        if (c == consumers_.end() || c->second.size() != 1 || node(c->second[0]).op_type() != op) continue;
        j = next_node(j, t);
        if (std::string(op) == "Clip" &&
            ((attr(j, "min") && attr(j, "min")->f() != 0) || (attr(j, "max") && attr(j, "max")->f() != 255)))
            fail_pattern(j, "only Clip(0, 255) after an add");
        if (node(j).output_size() != 1) fail_node(j, "expected one output");
        t = node(j).output(0);
    }
    Value v;
    v.layer = add_layer(l, p, i);
    v.shape = l.out;
    values_[t] = v;
}

void Importer::pad(int i) {
    const auto& n = node(i);
    if (n.input_size() < 1 || n.output_size() != 1) fail_node(i, "expected one output");
    Value v = value_of(i, n.input(0));
    if (v.raw || v.flat) fail_node(i, "its input is not a uint8 activation map");
    const auto* mode = attr(i, "mode");
    if (mode && mode->s() != "constant")
        fail_node(i, fmt::format("mode {}: only zero constant pads", mode->s()));
    std::vector<int64_t> p = attr_ints(i, "pads");
    double value = attr(i, "value") ? attr(i, "value")->f() : 0.0;
    if (n.input_size() >= 2 && !n.input(1).empty()) {
        const Const* c = konst(n.input(1));
        if (!c) fail_node(i, "pads are not a constant");
        p = c->v;
    }
    if (n.input_size() >= 3 && !n.input(2).empty()) {
        const Const* c = konst(n.input(2));
        if (!c) fail_node(i, "the pad value is not a constant");
        value = double(scalar(i, *c, "pad value"));
    }
    if (value != 0) fail_node(i, fmt::format("pad value {}: only zero pads", value));
    if (p.size() != 8) fail_node(i, fmt::format("{} pads: 8 expected (NCHW begins, then ends)", p.size()));
    if (p[0] || p[1] || p[4] || p[5]) fail_node(i, "pads on the batch or channel axis");
    for (int64_t x : p)
        if (x < 0 || x > kMaxDim) fail_node(i, fmt::format("pad {} out of 0..{}", x, kMaxDim));
    v.pt += int(p[2]), v.pl += int(p[3]), v.pb += int(p[6]), v.pr += int(p[7]);
    if (v.pt > kMaxDim || v.pb > kMaxDim || v.pl > kMaxDim || v.pr > kMaxDim)
        fail_node(i, "padding too large");
    alias(i, v);
}

void Importer::host_node(int i) {
    const auto& n = node(i);
    int source = -2;
    for (const auto& in : n.input()) {
        if (in.empty() || consts_.count(in)) continue;
        auto it = values_.find(in);
        if (it == values_.end()) fail_node(i, fmt::format("input '{}' is not computed here", in));
        if (it->second.padded()) fail_node(i, "a Pad before it");
        source = it->second.layer;
    }
    if (source < 0) fail_node(i, "it reads no layer's output");
    Value v;
    v.layer = source;
    v.host = true;
    for (const auto& o : n.output())
        values_[o] = v;
    host_nodes_.push_back(n.op_type());
    host_sources_.push_back(i);
}

} // namespace gap8::onnx_import::detail
