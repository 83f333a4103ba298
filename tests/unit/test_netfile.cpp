// Network files (kernels/netfile): every file of configs/networks gives exactly the Network and the NetParams
// of the built-in family (net::build_network with synthetic_params seed 1, or the DORY blobs), a hand-written
// network with .npy parameters, and the errors of bad files, each with its file, line and key path.
#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <thread>

#include <sys/stat.h>

#include <fmt/format.h>

#include "kernels/deploy/image.h"
#include "kernels/net/family.h"
#include "kernels/netfile/netfile.h"
#include "kernels/netfile/npy.h"
#include "kernels/plan/plan.h"
#include "kernels/ref/image.h"
#include "kernels/ref/infer.h"
#include "kernels/ref/ops.h"
#include "kernels/run/runner_program.h"
#include "kernels/weights/dory_blob.h"
#include "kernels/weights/synthetic.h"
#include "sim/config/config.h"
#include "sim/config/yaml_reader.h"
#include "tests/support/test_machine.h"

using namespace gap8;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

const std::string kNetworks = GAP8SIM_SOURCE_DIR "/configs/networks/";
const std::string kDory = GAP8SIM_SOURCE_DIR "/data/pulp-dronet/dory-v3/";

/// Every field of every layer, and the input, id and variant.
void require_same_network(const net::Network& got, const net::Network& want) {
    CHECK(got.id == want.id);
    CHECK(got.variant.block == want.variant.block);
    CHECK(got.variant.gamma == want.variant.gamma);
    CHECK(got.variant.bypass == want.variant.bypass);
    CHECK(got.input == want.input);
    CHECK(got.input_buffer_bytes == want.input_buffer_bytes);
    CHECK(got.family == want.family);
    REQUIRE(got.layers.size() == want.layers.size());
    for (size_t i = 0; i < got.layers.size(); ++i) {
        const net::Layer &a = got.layers[i], &b = want.layers[i];
        INFO("layer " << i << " " << b.name);
        CHECK(a.name == b.name);
        CHECK(a.dory_name == b.dory_name);
        CHECK(a.op == b.op);
        CHECK(a.in == b.in);
        CHECK(a.out == b.out);
        CHECK(a.win == b.win);
        CHECK(a.groups == b.groups);
        CHECK(a.input == b.input);
        CHECK(a.input2 == b.input2);
        CHECK(a.bn_bits == b.bn_bits);
        CHECK(a.out_int32 == b.out_int32);
        CHECK(a.bias == b.bias);
    }
}

/// Weights, bias, k, lambda, shift, add and avg multipliers of every layer.
void require_same_params(const net::NetParams& got, const net::NetParams& want) {
    REQUIRE(got.layers.size() == want.layers.size());
    for (size_t i = 0; i < got.layers.size(); ++i) {
        const net::LayerParams &a = got.layers[i], &b = want.layers[i];
        INFO("layer " << i);
        CHECK(a.weights == b.weights);
        CHECK(a.bias == b.bias);
        CHECK(a.k == b.k);
        CHECK(a.lambda == b.lambda);
        CHECK(a.shift == b.shift);
        CHECK(a.add_m1 == b.add_m1);
        CHECK(a.add_m2 == b.add_m2);
        CHECK(a.avg_mul == b.avg_mul);
        CHECK(a.avg_add == b.avg_add);
    }
}

/// A folder of its own under the build tree (CTest runs the cases in parallel).
struct TempDir {
    fs::path dir;
    explicit TempDir(const std::string& name)
        : dir(fs::path(GAP8SIM_BINARY_DIR) / "tests" / "netfile_tmp" / name) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~TempDir() { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(dir / name, std::ios::binary) << bytes;
        return (dir / name).string();
    }
    std::string path(const std::string& name) const { return (dir / name).string(); }
};

/// An .npy file's bytes (format 1.0 unless `major` says otherwise), as numpy.save writes them.
template <class T>
std::string npy(const std::string& descr, const std::vector<int64_t>& shape, const std::vector<T>& values,
                int major = 1, const std::string& order = "False") {
    std::string dims;
    for (int64_t d : shape)
        dims += std::to_string(d) + (shape.size() == 1 ? "," : ", ");
    if (shape.size() > 1) dims.resize(dims.size() - 2);
    std::string header =
        "{'descr': '" + descr + "', 'fortran_order': " + order + ", 'shape': (" + dims + "), }";
    const size_t prefix = major == 1 ? 10 : 12;
    while ((prefix + header.size() + 1) % 64 != 0)
        header += ' ';
    header += '\n';
    std::string out = std::string("\x93NUMPY", 6) + char(major) + char(0);
    const uint32_t len = uint32_t(header.size());
    out += char(len & 0xFF);
    out += char(len >> 8);
    if (major != 1) out += std::string{char(len >> 16), char(len >> 24)};
    out += header;
    out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    return out;
}

std::vector<int8_t> ramp(size_t n, int mod = 11) {
    std::vector<int8_t> v(n);
    for (size_t i = 0; i < n; ++i)
        v[i] = int8_t(int(i % size_t(mod)) - mod / 2);
    return v;
}

/// The deployment image `gap8sim run` would load for a network: the planner's tiles, the synthetic input.
deploy::DeployImage image_of(const net::Network& net, const net::NetParams& params) {
    const Gap8Params platform = test::default_params();
    const deploy::RunnerMemory memory = run::runner_program(platform).memory;
    plan::PlannerLimits limits = plan::planner_limits(platform);
    limits.l1_budget_override_bytes = std::min(limits.l1_budget_bytes(), int64_t(memory.l1_heap_bytes));
    const plan::NetworkPlan plan = plan::plan_network(net, limits);
    static const ref::Tensor input = ref::synthetic_image();
    deploy::ImageSpec spec;
    spec.net = &net;
    spec.params = &params;
    spec.input = &input;
    for (const plan::LayerPlan& l : plan.layers)
        spec.tilings.push_back(l.tiling);
    spec.cores = limits.cores;
    return deploy::build_image(spec, memory);
}

/// The two images are the same byte for byte (L2: header, layer records, input; L3: the blobs).
void require_same_image(const net::Network& a_net, const net::NetParams& a, const net::Network& b_net,
                        const net::NetParams& b) {
    const deploy::DeployImage x = image_of(a_net, a), y = image_of(b_net, b);
    CHECK(x.l2_base == y.l2_base);
    CHECK(x.l2_bytes == y.l2_bytes);
    CHECK(x.l3_bytes == y.l3_bytes);
    CHECK(x.kernels == y.kernels);
    CHECK(x.tiles == y.tiles);
}

} // namespace

TEST_CASE("Each family network file is build_network + synthetic_params(seed 1)", "[netfile]") {
    std::vector<net::Variant> variants = net::resblock_family();
    variants.push_back({net::Block::Depthwise, 0.125, false});
    for (const net::Variant& v : variants) {
        const std::string file = kNetworks + net::variant_id(v) + ".yaml";
        INFO(file);
        REQUIRE(fs::exists(file));
        const netfile::NetworkFile f = netfile::read_network_file(file);
        const net::Network want = net::build_network(v);
        require_same_network(f.net, want);
        const net::NetParams want_params = weights::synthetic_params(want, 1);
        require_same_params(f.params, want_params);
        require_same_image(f.net, f.params, want, want_params);
    }
}

TEST_CASE("The deployed networks' files are build_network + their DORY blobs and shifts", "[netfile]") {
    const struct {
        const char* file;
        net::Variant variant;
        const char* blobs;
    } cases[] = {
        {"pulp-dronet-v3.yaml", {net::Block::ResBlock, 1.0, true}, "pulp-dronet-v3"},
        {"tiny-pulp-dronet-v3.yaml", {net::Block::Depthwise, 0.125, false}, "tiny-pulp-dronet-v3"},
    };
    for (const auto& c : cases) {
        INFO(c.file);
        // The project ships the data (data/README.md): missing, it is a failure, never a skip.
        REQUIRE(fs::exists(kDory + c.blobs + "/MatMul14_weights.hex"));
        const netfile::NetworkFile f = netfile::read_network_file(kNetworks + c.file);
        const net::Network want = net::build_network(c.variant);
        require_same_network(f.net, want);
        const net::NetParams want_params = weights::load_dory_params(want, kDory + c.blobs);
        require_same_params(f.params, want_params);
        require_same_image(f.net, f.params, want, want_params);
        // And the reference gives the same outputs.
        const ref::Tensor img = ref::synthetic_image();
        CHECK(ref::infer(f.net, f.params, img).outputs == ref::infer(want, want_params, img).outputs);
    }
}

TEST_CASE("A hand-written conv + avgpool + linear network with .npy parameters", "[netfile]") {
    const TempDir d("hand_written");
    const std::vector<int8_t> conv_w = ramp(4 * 3 * 3 * 3), fc_w = ramp(2 * 4 * 4 * 4, 7);
    const std::vector<int64_t> k = {30000, -20000, 1 << 14, 0}, lambda = {1 << 20, 3 << 20, -5, 1 << 21};
    const std::vector<int8_t> bias = {5, -7};
    d.write("conv_w.npy", npy("|i1", {4, 3, 3, 3}, conv_w));
    d.write("conv_k.npy", npy("<i8", {4}, k));
    d.write("conv_lambda.npy", npy("<i8", {4}, lambda, 2)); // format 2.0 is read too
    d.write("fc_w.npy", npy("|i1", {2, 64}, fc_w));
    d.write("fc_b.npy", npy("|i1", {2}, bias));
    const std::string file = d.write("net.yaml", R"(# two layers and a head
network:
  name: hand-made
  input: {h: 8, w: 8, c: 3}
  parameters: per_layer
layers:
  - name: conv
    op: conv
    out_c: 4
    kernel: 3
    pad: [1, 1, 1, 1]
    weights: conv_w.npy
    k: conv_k.npy
    lambda: conv_lambda.npy
    shift: 16
  - {name: pool, op: avgpool, kernel: 2, avg: {mul: 3, add: -1}, shift: 1}
  - {name: head, op: linear, out_c: 2, in_features: 64, weights: fc_w.npy, bias: fc_b.npy}
)");
    const netfile::NetworkFile f = netfile::read_network_file(file);
    CHECK(f.net.id == "hand-made");
    CHECK(f.net.input == net::Shape{8, 8, 3});
    REQUIRE(f.net.layers.size() == 3);
    const net::Layer &conv = f.net.layers[0], &pool = f.net.layers[1], &head = f.net.layers[2];
    CHECK(conv.dory_name == "ConvBNRelu0");
    CHECK(conv.win == net::Window::square(3, 1, 1));
    CHECK(conv.out == net::Shape{8, 8, 4});
    CHECK(pool.dory_name == "AvgPool1");
    CHECK(pool.op == net::Op::AvgPool);
    CHECK(pool.win == net::Window::square(2, 2, 0)); // a pool's stride defaults to its kernel
    CHECK(pool.out == net::Shape{4, 4, 4});
    CHECK(pool.input == 0);
    CHECK(head.dory_name == "MatMul2");
    CHECK(head.in == net::Shape{4, 4, 4});
    CHECK(head.out == net::Shape{1, 1, 2});
    CHECK(head.out_int32);
    CHECK(head.bias);
    const auto& p = f.params.layers;
    CHECK(p[0].weights == conv_w);
    CHECK(p[0].k == k);
    CHECK(p[0].lambda == lambda);
    CHECK(p[0].shift == 16);
    CHECK((p[1].avg_mul == 3 && p[1].avg_add == -1 && p[1].shift == 1));
    CHECK(p[2].weights == fc_w);
    CHECK(p[2].bias == bias);

    // The reference runs it and computes what its operators compute, layer by layer.
    ref::Tensor in(f.net.input);
    for (size_t i = 0; i < in.data.size(); ++i)
        in.data[i] = uint8_t(i * 37 % 251);
    const ref::InferResult r = ref::infer(f.net, f.params, in);
    const ref::Tensor c = ref::conv_bn_relu(in, conv_w, {conv.win, 1, 4}, k, lambda, 16);
    const ref::Tensor a = ref::avgpool(c, pool.win, 3, -1, 1);
    CHECK(r.outputs == ref::linear_out32(a, fc_w, 2, bias));
}

TEST_CASE("bn_bits 32: int32 constants in a DORY blob and in .npy files", "[netfile]") {
    const TempDir d("bn_bits_32");
    // A 1x1 conv on 4x4x2 with 3 outputs: blob = 6 weights + 3 int32 k + 3 int32 lambda.
    std::string blob = {1, 2, 3, 4, 5, 6};
    for (int32_t v : {100, -200, 300, 7, 8, -9})
        blob.append(reinterpret_cast<const char*>(&v), 4);
    d.write("c_weights.hex", blob);
    d.write("w.npy", npy("|i1", {3, 1, 1, 3}, std::vector<int8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
    d.write("k.npy", npy("<i4", {3}, std::vector<int32_t>{1, 2, 3}));
    d.write("l.npy", npy("<i8", {3}, std::vector<int64_t>{-1, -2, -3})); // int64 values that fit in int32
    const std::string file = d.write("net.yaml", R"(network:
  name: thirty-two
  input: {h: 4, w: 4, c: 2}
  bn_bits: 32
  parameters: per_layer
layers:
  - {name: a, op: conv, out_c: 3, kernel: 1, weights: c_weights.hex, shift: 31}
  - {name: b, op: conv, out_c: 3, kernel: [1, 1], stride: [2, 1], weights: w.npy, k: k.npy, lambda: l.npy, shift: 3}
  - {name: fc, op: linear, out_c: 2, out_int32: false, weights: fc.npy, k: k2.npy, lambda: k2.npy, shift: 4}
)");
    d.write("fc.npy", npy("|i1", {2, 2 * 4 * 3}, ramp(2 * 24)));
    d.write("k2.npy", npy("<i4", {2}, std::vector<int32_t>{9, -9}));
    const netfile::NetworkFile f = netfile::read_network_file(file);
    REQUIRE(f.net.layers.size() == 3);
    CHECK(f.net.layers[0].bn_bits == 32);
    CHECK(f.params.layers[0].weights == std::vector<int8_t>{1, 2, 3, 4, 5, 6});
    CHECK(f.params.layers[0].k == std::vector<int64_t>{100, -200, 300});
    CHECK(f.params.layers[0].lambda == std::vector<int64_t>{7, 8, -9});
    CHECK(f.net.layers[1].out == net::Shape{2, 4, 3});
    CHECK(f.params.layers[1].lambda == std::vector<int64_t>{-1, -2, -3});
    CHECK_FALSE(f.net.layers[2].out_int32);
    CHECK(f.net.layers[2].dory_name == "MatMul2");
    CHECK(f.params.layers[2].k == std::vector<int64_t>{9, -9});
    ref::Tensor in(f.net.input);
    CHECK(ref::infer(f.net, f.params, in).layers.size() == 3);
}

TEST_CASE("A hand-written network with synthetic parameters on another input shape", "[netfile]") {
    const TempDir d("synthetic_shape");
    const std::string file = d.write("net.yaml", R"(network:
  name: small synthetic
  input: {h: 32, w: 24, c: 2}
  parameters: {synthetic: {seed: 7}}
layers:
  - {name: c1, op: conv, out_c: 8, kernel: [3, 5], stride: 2, pad: [1, 1, 2, 2]}
  - {name: dw, op: depthwise, kernel: 3, pad: 1}
  - {name: c2, op: conv, out_c: 8, kernel: 1, input: c1}
  - {name: sum, op: add, input: dw, input2: c2}
  - {name: gap, op: global_avgpool}
  - {name: fc, op: linear, out_c: 3}
)");
    const netfile::NetworkFile f = netfile::read_network_file(file);
    REQUIRE(f.net.layers.size() == 6);
    CHECK(f.net.layers[0].out == net::Shape{16, 12, 8});
    CHECK(f.net.layers[1].groups == 8);
    CHECK(f.net.layers[1].dory_name == "ConvDWBNRelu1");
    CHECK(f.net.layers[3].input == 1);
    CHECK(f.net.layers[3].input2 == 2);
    CHECK(f.net.layers[4].win == net::Window{16, 12, 1, 1, 0, 0, 0, 0});
    CHECK(f.net.layers[4].out == net::Shape{1, 1, 8});
    CHECK(f.net.layers[5].dory_name == "MatMul5");
    CHECK(f.params.layers[0].weights.size() == 8 * 3 * 5 * 2);
    CHECK(f.params.layers[0].k.size() == 8);
    CHECK(f.params.layers[3].add_m1 == 32);
    ref::Tensor in(f.net.input);
    CHECK(ref::infer(f.net, f.params, in).outputs.size() == 3);
}

namespace {

/// The message read_network_file throws for `yaml` (written to DIR/net.yaml), "" when it reads.
std::string error_of(const TempDir& d, const std::string& yaml) {
    const std::string file = d.write("net.yaml", yaml);
    try {
        netfile::read_network_file(file);
    } catch (const config::ConfigError& e) {
        return e.what();
    }
    return "";
}

/// A network file's head: per-layer parameters, an 8x8x1 input; the layers start on line 6.
const std::string kHead = R"(network:
  name: n
  input: {h: 8, w: 8, c: 1}
  parameters: per_layer
layers:
)";
/// The same with synthetic parameters.
const std::string kSyntheticHead = R"(network:
  name: n
  input: {h: 8, w: 8, c: 1}
  parameters: {synthetic: {seed: 3}}
layers:
)";

} // namespace

TEST_CASE("Network file errors: keys, types, ranges, with file, line and key path", "[netfile]") {
    const TempDir d("errors_keys");
    const std::string f = d.path("net.yaml");
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernal: 3}\n"),
               Equals(f + ":6: layers[0].kernal: unknown key (did you mean kernel?)"));
    CHECK_THAT(error_of(d, "netwrk: {}\nlayers: []\n"),
               Equals(f + ":1: netwrk: unknown key (did you mean network?)"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernel: 3, colour: red}\n"),
        Equals(f +
               ":6: layers[0].colour: unknown key (a layer has name, dory_name, op, input, input2, out_c, "
               "kernel, stride, pad, out_int32, in_features, weights, k, lambda, bias, shift, add, avg)"));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: convv, out_c: 2, kernel: 3}\n"),
               Equals(f +
                      ":6: layers[0].op: unknown op \"convv\" (did you mean conv?) (ops: conv, depthwise, "
                      "maxpool, avgpool, global_avgpool, add, linear)"));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: four, kernel: 3}\n"),
               Equals(f + ":6: layers[0].out_c: expected an unsigned integer, got \"four\""));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernel: {h: 3}}\n"),
               Equals(f + ":6: layers[0].kernel: expected an unsigned integer or [kh, kw], got a map"));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernel: 3, pad: [1, 1]}\n"),
               Equals(f +
                      ":6: layers[0].pad: expected an unsigned integer or [top, bottom, left, right], got a "
                      "sequence of 2"));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernel: 0}\n"),
               Equals(f + ":6: layers[0].kernel: 0 is out of range [1, 4096]"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: c, op: maxpool, kernel: 2, out_c: 2}\n"),
        Equals(f + ":6: layers[0].out_c: a maxpool layer has no out_c (its keys: name, dory_name, op, input, "
                   "kernel, stride, pad)"));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernel: 3, shift: 9}\n"),
               Equals(f +
                      ":6: layers[0].shift: network.parameters is synthetic: every layer's parameters come "
                      "from the seed (remove this key, or give every layer's parameters with parameters: "
                      "per_layer)"));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: conv, kernel: 3}\n"),
               Equals(f + ":6: layers[0].out_c: missing: the conv's output channels"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernel: 9}\n"),
        Equals(f + ":6: layers[0].kernel: a 9x9 kernel on a 8x8 input (8x8 padded): the kernel must fit in "
                   "the padded input"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernel: 3, pad: 3}\n"),
        Equals(f + ":6: layers[0].pad: pads [3, 3, 3, 3] with a 3x3 kernel: a pad must be smaller than the "
                   "kernel along its axis"));
    CHECK_THAT(
        error_of(d, kHead + "  - {name: c, op: conv, out_c: 2, kernel: 1, weights: w.npy, k: k.npy, lambda: "
                            "k.npy, shift: 63}\n"),
        Equals(f + ":6: layers[0].shift: 63 is out of range [0, 62]"));
    CHECK_THAT(error_of(d, R"(network:
  name: n
  input: {h: 8, w: 8, c: 1}
  bn_bits: 16
  parameters: per_layer
layers: [{name: p, op: maxpool, kernel: 2}]
)"),
               Equals(f + ":4: network.bn_bits: 16: k and lambda are 32 or 64 bits"));
    CHECK_THAT(error_of(d, R"(network:
  name: n
  input: {h: 8, w: 0, c: 1}
  parameters: per_layer
layers: [{name: p, op: maxpool, kernel: 2}]
)"),
               Equals(f + ":3: network.input.w: 0 is out of range [1, 4096]"));
    CHECK_THAT(error_of(d, R"(network:
  name: n
  input: {h: 8, w: 8, c: 1}
  parameters: {synthetic: {seed: -1}}
layers: [{name: p, op: maxpool, kernel: 2}]
)"),
               Equals(f + ":4: network.parameters.synthetic.seed: expected an unsigned integer, got \"-1\""));
    CHECK_THAT(
        error_of(d, R"(network:
  name: n
  input: {h: 8, w: 8, c: 1}
  parameters: random
layers: [{name: p, op: maxpool, kernel: 2}]
)"),
        Equals(f + ":4: network.parameters: expected per_layer or {synthetic: {seed: N}}, got \"random\""));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: c, op: conv, out_c: 2, kernel: 3, out_c: 4}\n"),
               Equals(f + ":6: layers[0].out_c: duplicate key (first given on line 6)"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - conv\n"),
        Equals(
            f +
            ":6: layers[0]: expected a map with keys name, dory_name, op, input, input2, out_c, kernel, "
            "stride, pad, out_int32, in_features, weights, k, lambda, bias, shift, add, avg, got \"conv\""));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: fc, op: linear, out_c: 2, out_int32: maybe}\n"),
               Equals(f + ":6: layers[0].out_int32: expected true or false, got \"maybe\""));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: fc, op: linear, out_c: 2, out_int32: false}\n"),
        Equals(f + ":6: layers[0].out_int32: synthetic parameters calibrate only convs: a requantised linear "
                   "(out_int32: false) needs its own weights, k and lambda (parameters: per_layer)"));
    CHECK_THAT(error_of(d, R"(network:
  name: n
  family: {block: resnet, gamma: 1.0, bypass: true}
  input: {h: 8, w: 8, c: 1}
  parameters: per_layer
layers: [{name: p, op: maxpool, kernel: 2}]
)"),
               Equals(f + ":3: network.family.block: unknown network 'resnet' (known: resblock, depthwise)"));
    CHECK_THAT(error_of(d, R"(network:
  name: n
  family: {block: resblock, gamma: 0.3, bypass: true}
  input: {h: 8, w: 8, c: 1}
  parameters: per_layer
layers: [{name: p, op: maxpool, kernel: 2}]
)"),
               Equals(f + ":3: network.family.gamma: gamma 0.3 is not one of 0.125, 0.25, 0.5, 1.0"));
    CHECK_THAT(
        error_of(d, R"(network:
  name: resblock-g1.0-bypass
  input: {h: 8, w: 8, c: 1}
  parameters: per_layer
layers: [{name: p, op: maxpool, kernel: 2}]
)"),
        Equals(f +
               ":2: network.name: \"resblock-g1.0-bypass\" is the id of a member of the built-in family: say "
               "so with network.family (its layers are then checked), or give the network another name"));
    CHECK_THAT(error_of(d, "network:\n  name: n\n  input: {h: 8, w: 8, c: 1}\n  parameters: per_layer\n"),
               Equals(f + ":1: layers: missing: the sequence of the network's layers"));
    CHECK_THAT(error_of(d, kHead + "  - {name: c, op: conv, out_c: 2, kernel: 1}\n    - x\n"),
               Contains(f + ":7: YAML syntax error"));
}

TEST_CASE("Network file errors: inputs and shapes", "[netfile]") {
    const TempDir d("errors_shapes");
    const std::string f = d.path("net.yaml");
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: a, op: conv, out_c: 2, kernel: 1, input: b}\n"
                                     "  - {name: b, op: conv, out_c: 2, kernel: 1}\n"),
        Equals(f + ":6: layers[0].input: \"b\" is layers[1] (line 7), which comes later: a layer reads the "
                   "network input (input) or a layer before it"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: a, op: conv, out_c: 2, kernel: 1}\n"
                                     "  - {name: b, op: conv, out_c: 2, kernel: 1, input: aa}\n"),
        Equals(f + ":7: layers[1].input: no layer before this one is named \"aa\" (did you mean a?); a layer "
                   "reads the network input (input) or a layer before it"));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: a, op: conv, out_c: 2, kernel: 1}\n"
                                            "  - {name: a, op: conv, out_c: 2, kernel: 1}\n"),
               Equals(f + ":7: layers[1].name: \"a\" is already layers[0] (line 6)"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: a, op: conv, out_c: 2, kernel: 1}\n"
                                     "  - {name: b, op: conv, out_c: 4, kernel: 1, input: input}\n"
                                     "  - {name: s, op: add, input: a, input2: b}\n"),
        Equals(f + ":8: layers[2].input2: b's output is 8x8x4, but a's output (input) is 8x8x2: an add takes "
                   "two tensors of one shape"));
    CHECK_THAT(error_of(d, kSyntheticHead + "  - {name: a, op: conv, out_c: 2, kernel: 1}\n"
                                            "  - {name: s, op: add, input2: input}\n"),
               Equals(f +
                      ":7: layers[1].input2: the network input is 8x8x1, but a's output (input) is 8x8x2: an "
                      "add takes two tensors of one shape"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: a, op: conv, out_c: 2, kernel: 1}\n"
                                     "  - {name: s, op: add, input: a}\n"),
        Equals(f + ":7: layers[1].input2: missing: an add's second operand (a layer's name, or input)"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: a, op: conv, out_c: 2, kernel: 1}\n"
                                     "  - {name: fc, op: linear, out_c: 2, in_features: 64}\n"),
        Equals(f + ":7: layers[1].in_features: 64 inputs, but its input a is 8x8x2 = 128 values (flattened "
                   "HWC)"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: fc, op: linear, out_c: 2}\n"
                                     "  - {name: fc2, op: linear, out_c: 2}\n"),
        Equals(f + ":7: layers[1].input: fc's outputs are raw int32 (out_int32: true); a layer reads uint8 "
                   "activations"));
    CHECK_THAT(
        error_of(d, kSyntheticHead + "  - {name: a, op: depthwise, kernel: 3, out_c: 2}\n"),
        Equals(f + ":6: layers[0].out_c: 2: a depthwise conv has its input's 1 channels (the network input "
                   "is 8x8x1)"));

    // A family file with a layer fewer than the variant's.
    {
        std::ifstream in(kNetworks + "resblock-g0.125-nobypass.yaml");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const size_t fc = text.find("  - {name: fc");
        REQUIRE(fc != std::string::npos);
        text.resize(fc);
        const int family_line =
            int(std::count(text.begin(), text.begin() + long(text.find("family:")), '\n')) + 1;
        CHECK_THAT(error_of(d, text),
                   Equals(fmt::format("{}:{}: network.family: resblock-g0.125-nobypass has 9 "
                                      "layers, the file 8",
                                      f, family_line)));
    }
    // A family file whose layers are not the variant's.
    std::ifstream in(kNetworks + "resblock-g0.125-nobypass.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = text.find("kernel: 5");
    REQUIRE(at != std::string::npos);
    text.replace(at, 9, "kernel: 3");
    const int line = int(std::count(text.begin(), text.begin() + long(at), '\n')) + 1;
    const int family_line =
        int(std::count(text.begin(), text.begin() + long(text.find("family:")), '\n')) + 1;
    CHECK_THAT(
        error_of(d, text),
        Equals(fmt::format("{}:{}: layers[0]: network.family (line {}) says resblock-g0.125-nobypass, but "
                           "this layer's window is 3x3 stride 2x2 pads [2, 2, 2, 2], that variant's layer 0 "
                           "has 5x5 stride 2x2 pads [2, 2, 2, 2]",
                           f, line, family_line)));
}

TEST_CASE("Network file errors: parameter files", "[netfile]") {
    const TempDir d("errors_files");
    const std::string f = d.path("net.yaml"), dir = d.dir.string();
    // conv 3x3, 2 outputs on 8x8x1: 18 weights, blob 18 + 2 x 2 x 8 = 50 bytes.
    const std::string conv = kHead + "  - {name: c, op: conv, out_c: 2, kernel: 3, weights: ";
    const std::string npy_tail = ", k: k.npy, lambda: k.npy, shift: 9}\n";
    d.write("k.npy", npy("<i8", {2}, std::vector<int64_t>{1, 2}));

    CHECK_THAT(
        error_of(d, conv + "nothere.npy" + npy_tail),
        Equals(f + ":6: layers[0].weights: " + dir + "/nothere.npy: cannot open: No such file or directory"));
    CHECK_THAT(error_of(d, conv + "c.bin, shift: 9}\n"),
               Equals(f + ":6: layers[0].weights: \"c.bin\": expected a DORY blob (*.hex) or a .npy file"));

    CHECK_THAT(
        error_of(d, conv + "c.hex, shift: 9}\n"),
        Equals(f + ":6: layers[0].weights: " + dir + "/c.hex: cannot open: No such file or directory"));
    fs::create_directory(d.dir / "c.hex");
    CHECK_THAT(
        error_of(d, conv + "c.hex, shift: 9}\n"),
        Equals(f + ":6: layers[0].weights: " + dir + "/c.hex: is a directory, not a DORY weight blob"));
    fs::remove(d.dir / "c.hex");
    d.write("c.hex", std::string(49, '\0'));
    CHECK_THAT(error_of(d, conv + "c.hex, shift: 9}\n"),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/c.hex: 49 bytes, but layer c (ConvBNRelu0) needs a "
                      "blob of 50 (18 int8 weights + 32 bytes of int64 k and "
                      "lambda)"));
    d.write("c.hex", std::string(50, '\0'));
    CHECK(error_of(d, conv + "c.hex, shift: 9}\n").empty());
    CHECK_THAT(error_of(d, conv + "c.hex, k: k.npy, shift: 9}\n"),
               Equals(f +
                      ":6: layers[0].k: the DORY blob in weights holds k and lambda (k: and lambda: go with "
                      ".npy weights)"));

    // .npy files: the wrong size, shape, type, a bad header.
    std::string w = npy("|i1", {2, 3, 3, 1}, ramp(18));
    d.write("w.npy", w.substr(0, w.size() - 1));
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: 145 bytes, but its header declares (2, 3, 3, 1) "
                      "int8 (18 bytes of data after a 128-byte header: 146 bytes)"));
    d.write("w.npy", w + "x");
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: 147 bytes, but its header declares (2, 3, 3, 1) "
                      "int8 (18 bytes of data after a 128-byte header: 146 bytes)"));
    d.write("w.npy", w);
    CHECK(error_of(d, conv + "w.npy" + npy_tail).empty());
    d.write("w.npy", npy("|i1", {2, 9}, ramp(18)));
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: shape (2, 9), expected (2, 3, 3, 1) for the "
                      "weights of layer c (ConvBNRelu0)"));
    d.write("w.npy", npy("<i4", {2, 3, 3, 1}, std::vector<int32_t>(18)));
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: int32, expected int8 for the weights of layer "
                      "c (ConvBNRelu0)"));
    d.write("w.npy", npy("<f4", {2, 3, 3, 1}, std::vector<float>(18)));
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: .npy header: dtype '<f4': only little-endian "
                      "int8 (|i1), int32 (<i4) and int64 (<i8) are read"));
    d.write("w.npy", npy("|i1", {2, 3, 3, 1}, ramp(18), 1, "True"));
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: .npy header: fortran_order is True: only "
                      "C-order arrays are read"));
    d.write("w.npy", npy("|i1", {2, 3, 3, 1}, ramp(18), 3));
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: .npy header: format version 3.0: only 1.0 and "
                      "2.0 are read"));
    d.write("w.npy", "PK\x03\x04 not an npy");
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: .npy header: not a .npy file (it does not "
                      "start with \\x93NUMPY)"));
    w[8] = char(0xFF); // a header longer than the file
    d.write("w.npy", w);
    CHECK_THAT(error_of(d, conv + "w.npy" + npy_tail),
               Equals(f + ":6: layers[0].weights: " + dir +
                      "/w.npy: .npy header: the file ends in its header (255 "
                      "bytes declared)"));
    d.write("w.npy", npy("|i1", {2, 3, 3, 1}, ramp(18)));
    d.write("k3.npy", npy("<i8", {3}, std::vector<int64_t>{1, 2, 3}));
    CHECK_THAT(error_of(d, conv + "w.npy, k: k3.npy, lambda: k.npy, shift: 9}\n"),
               Equals(f + ":6: layers[0].k: " + dir +
                      "/k3.npy: shape (3,), expected (2,) for the k of layer c "
                      "(ConvBNRelu0)"));
    CHECK_THAT(error_of(d, conv + "w.npy, lambda: k.npy, shift: 9}\n"),
               Equals(f + ":6: layers[0].k: missing: the k of each output channel (.npy, int64 or int32)"));
}

TEST_CASE("Parameter files that are pipes are read up to one byte past what the layer needs", "[netfile]") {
    const TempDir d("pipes");
    const std::string f = d.path("net.yaml"), dir = d.dir.string();
    const std::string yaml =
        kHead +
        "  - {name: c, op: conv, out_c: 2, kernel: 3, weights: w.npy, k: k.npy, lambda: k.npy, shift: 9}\n";
    d.write("k.npy", npy("<i8", {2}, std::vector<int64_t>{1, 2}));
    const std::string w = npy("|i1", {2, 3, 3, 1}, ramp(18));
    const auto old_sigpipe = std::signal(SIGPIPE, SIG_IGN); // the reader may stop before the writer does
    for (const std::string& bytes : {w, w + std::string(100000, '\1'), w.substr(0, w.size() - 2)}) {
        fs::remove(d.dir / "w.npy");
        REQUIRE(mkfifo(d.path("w.npy").c_str(), 0600) == 0);
        std::thread writer([&] { std::ofstream(d.path("w.npy"), std::ios::binary) << bytes; });
        const std::string error = error_of(d, yaml);
        writer.join();
        if (bytes.size() == w.size())
            CHECK(error.empty());
        else
            CHECK_THAT(error,
                       Equals(f + ":6: layers[0].weights: " + dir +
                              "/w.npy: " + (bytes.size() > w.size() ? "more than 146" : "144") +
                              " bytes, but its header declares (2, 3, 3, 1) int8 (18 bytes of data after a "
                              "128-byte header: 146 bytes)"));
    }
    std::signal(SIGPIPE, old_sigpipe);
}

TEST_CASE("The .npy header parser reads numpy's headers and nothing else", "[netfile]") {
    const std::string good = npy("<i8", {3, 4}, std::vector<int64_t>(12));
    const netfile::NpyHeader h = netfile::parse_npy_header(good, "x.npy");
    CHECK(h.type == netfile::NpyType::I64);
    CHECK(h.shape == std::vector<int64_t>{3, 4});
    CHECK(h.data_offset == 128); // numpy pads the header to a multiple of 64 bytes
    CHECK(netfile::parse_npy_header(npy("|i1", {}, std::vector<int8_t>{1}), "x").shape.empty());
    auto header = [](const std::string& dict) {
        std::string s = std::string("\x93NUMPY\x01\x00", 8);
        s += char(dict.size());
        s += '\0';
        return s + dict;
    };
    CHECK(
        netfile::parse_npy_header(header("{\"descr\":\"<i4\",\"shape\":(5,),\"fortran_order\":False}\n"), "x")
            .shape == std::vector<int64_t>{5});
    CHECK_THROWS_WITH(netfile::parse_npy_header(header("{'descr': '<i4', 'shape': (5,)}"), "x"),
                      Equals("x: .npy header: no 'fortran_order'"));
    CHECK_THROWS_WITH(
        netfile::parse_npy_header(header("{'descr': '>i4', 'fortran_order': False, 'shape': ()}"), "x"),
        Contains("dtype '>i4'"));
    CHECK_THROWS_WITH(netfile::parse_npy_header(
                          header("{'descr': '<i4', 'fortran_order': False, 'shape': (99999999999,)}"), "x"),
                      Equals("x: .npy header: a dimension larger than 67108864 elements"));
    CHECK_THROWS_WITH(netfile::parse_npy_header(
                          header("{'descr': '<i4', 'fortran_order': False, 'shape': (8192, 8193)}"), "x"),
                      Equals("x: .npy header: the shape has more than 67108864 elements"));
    CHECK_THROWS_WITH(netfile::parse_npy_header(
                          header("{'descr': '<i4', 'fortran_order': False, 'shape': (2, 3), 'x': 1}"), "x"),
                      Equals("x: .npy header: unknown key 'x' (numpy writes descr, fortran_order, shape)"));
    CHECK_THROWS_WITH(
        netfile::parse_npy_header(header("{'descr': '<i4', 'fortran_order': False, 'shape': (2, 3)} x"), "x"),
        Equals("x: .npy header: 'x' after the dict's end"));
    CHECK_THROWS_WITH(netfile::parse_npy_header(std::string("\x93NUMPY\x01", 7), "x"),
                      Contains("not a .npy file"));
}

TEST_CASE("Network file errors: a value of the wrong kind anywhere is an error at its key", "[netfile]") {
    const TempDir d("errors_kinds");
    const std::string f = d.path("net.yaml");
    const std::string layer =
        "  - {name: c, op: conv, out_c: 2, kernel: 1, weights: w.npy, k: k.npy, lambda: k.npy, "
        "shift: 1}\n";
    const struct {
        std::string yaml, message;
    } cases[] = {
        {"", ": an empty file: a network file has network: and layers:"}, // a null document
        {"[1, 2]\n", ":1: expected a map with keys network, layers, got a sequence"},
        {"network: []\nlayers: []\n",
         ":1: network: expected a map with keys name, family, input, input_buffer_bytes, bn_bits, "
         "parameters, got a sequence"},
        {kHead.substr(0, kHead.size() - 8) + "layers: {a: 1}\n", ":5: layers: expected a sequence of layers"},
        {kHead.substr(0, kHead.size() - 8) + "layers: []\n",
         ":5: layers: expected a sequence of layers (- {name: "
         "..., op: ...}), got an empty one"},
        {"network:\n  name: n\n  input: [8, 8, 1]\n  parameters: per_layer\nlayers: [{name: p, op: maxpool, "
         "kernel: "
         "2}]\n",
         ":3: network.input: expected a map with keys h, w, c, got a sequence"},
        {"network:\n  name: n\n  family: true\n  input: {h: 8, w: 8, c: 1}\n  parameters: per_layer\nlayers: "
         "[{name: p, op: maxpool, kernel: 2}]\n",
         ":3: network.family: expected a map with keys block, gamma, bypass, got \"true\""},
        {"network:\n  name: n\n  input: {h: 8, w: 8, c: 1}\n  parameters: {synthetic: 5}\nlayers: [{name: p, "
         "op: "
         "maxpool, kernel: 2}]\n",
         ":4: network.parameters.synthetic: expected a map with keys seed, got \"5\""},
        {"network:\n  name: n\n  input: {h: 8, w: 8, c: 1}\n  parameters: {synth: {seed: 1}}\nlayers: "
         "[{name: p, "
         "op: maxpool, kernel: 2}]\n",
         ":4: network.parameters.synth: unknown key (did you mean synthetic?)"},
        {"network:\n  name: [n]\n  input: {h: 8, w: 8, c: 1}\n  parameters: per_layer\nlayers: [{name: p, "
         "op: "
         "maxpool, kernel: 2}]\n",
         ":2: network.name: expected a string, got a sequence"},
        {kHead + "  - {name: c, op: conv, out_c: 2, kernel: [[1]]}\n",
         ":6: layers[0].kernel: expected an unsigned integer or [kh, kw], got a sequence"},
        {kHead + "  - {name: c, op: conv, out_c: 2, kernel: [1, 2, 3]}\n",
         ":6: layers[0].kernel: expected an unsigned integer or [kh, kw], got a sequence of 3"},
        {kHead + "  - {name: [c], op: conv, out_c: 2, kernel: 1}\n",
         ":6: layers[0].name: expected a string, got a sequence"},
        {kHead + "  - {name: c c, op: conv, out_c: 2, kernel: 1}\n",
         ":6: layers[0].name: \"c c\": a name is printable ASCII without spaces"},
        {kHead + "  - {name: input, op: conv, out_c: 2, kernel: 1}\n",
         ":6: layers[0].name: \"input\" names the network input; give the layer another name"},
        {kHead + "  - {op: conv, out_c: 2, kernel: 1}\n",
         ":6: layers[0].name: missing: every layer has a name (other layers' input names it)"},
        {kHead + "  - {name: c, out_c: 2, kernel: 1}\n",
         ":6: layers[0].op: missing: what the layer computes"},
        {kHead + "  - {name: c, op: [conv], out_c: 2, kernel: 1}\n",
         ":6: layers[0].op: expected a string, got a sequence"},
        {kHead + "  - {name: c, op: conv, out_c: 2, kernel: 1, input: {a: 1}}\n",
         ":6: layers[0].input: expected a string, got a map"},
        {kHead + layer + "  - {name: s, op: add, input2: c, add: 5, shift: 1}\n",
         ":7: layers[1].add: expected a map with keys m1, m2, got \"5\""},
        {kHead + layer + "  - {name: s, op: add, input2: c, add: {m1: 1}, shift: 1}\n",
         ":7: layers[1].add.m2: missing"},
        {kHead + layer + "  - {name: s, op: add, input2: c, add: {m1: 1, m2: 70000}, shift: 1}\n",
         ":7: layers[1].add.m2: 70000 is out of range [0, 65535]"},
        {kHead + layer + "  - {name: s, op: add, input2: c, add: {m1: 1, m2: 1}}\n",
         ":7: layers[1].shift: missing: the requantisation's right shift"},
        {kHead + layer + "  - {name: p, op: avgpool, kernel: 2, avg: [1]}\n",
         ":7: layers[1].avg: expected a map with keys mul, add, got a sequence"},
        {kHead + layer + "  - {name: p, op: avgpool, kernel: 2, avg: {mul: x}}\n",
         ":7: layers[1].avg.mul: expected an integer, got \"x\""},
        {kHead + layer + "  - {name: p, op: global_avgpool, kernel: 2}\n",
         ":7: layers[1].kernel: a global_avgpool layer has no kernel (its keys: name, dory_name, op, input, "
         "shift, "
         "avg)"},
        {kHead + layer + "  - {name: fc, op: linear, out_c: 2, weights: w.npy, shift: 3}\n",
         ":7: layers[1].shift: a raw linear (out_int32: true) has no shift: its outputs are the int32 sums"},
        {kHead + layer + "  - {name: fc, op: linear, out_c: 2, weights: w.npy, k: k.npy}\n",
         ":7: layers[1].k: a raw linear (out_int32: true) has no k"},
        {kHead + layer + "  - {name: fc, op: linear, out_c: 2, out_int32: false, bias: b.npy}\n",
         ":7: layers[1].bias: a requantised linear (out_int32: false) has no bias: fold it into lambda"},
        {kHead + "  - {name: c, op: conv, out_c: 2, kernel: 1, shift: 1}\n",
         ":6: layers[0].weights: missing: a DORY blob (*.hex: int8 weights, then k and lambda) or an int8 "
         ".npy"},
        {kHead + "  - {name: c, op: conv, out_c: 2, kernel: 1, weights: '', shift: 1}\n",
         ":6: layers[0].weights: an empty string"},
    };
    for (const auto& c : cases) {
        INFO(c.yaml);
        CHECK_THAT(error_of(d, c.yaml), Catch::Matchers::StartsWith(f + c.message));
    }
}

TEST_CASE("Network file: the input buffer, and a family file must keep the camera buffer", "[netfile]") {
    const std::string family = GAP8SIM_SOURCE_DIR "/configs/networks/resblock-g0.125-nobypass.yaml";
    CHECK(gap8::netfile::read_network_file(family).net.input_buffer_bytes == 80000);
    std::string text = gap8::config::read_text_file(family);
    const std::string line = "  input_buffer_bytes: 80000";
    const size_t at = text.find(line);
    REQUIRE(at != std::string::npos);
    const std::string dir = GAP8SIM_BINARY_DIR "/tests/netfile_tmp/input_buffer";
    std::filesystem::create_directories(dir);
    const std::string without = dir + "/without.yaml";
    std::ofstream(without) << text.substr(0, at) << text.substr(text.find('\n', at) + 1);
    CHECK_THROWS_WITH(
        gap8::netfile::read_network_file(without),
        Catch::Contains("network.family: the family's input buffer is the app's 80000-byte camera "
                        "buffer: say input_buffer_bytes: 80000"));
    const std::string small = dir + "/small.yaml";
    std::ofstream(small)
        << "network:\n  name: tiny\n  input: {h: 4, w: 4, c: 1}\n  input_buffer_bytes: 8\n"
           "  parameters: {synthetic: {seed: 1}}\nlayers:\n  - {name: p, op: maxpool, kernel: 2}\n";
    CHECK_THROWS_WITH(
        gap8::netfile::read_network_file(small),
        Catch::Contains("network.input_buffer_bytes: 8 bytes cannot hold the 4x4x1 input (16 bytes)"));
}

TEST_CASE(
    "Network file: k and lambda outside the range the kernels compute exactly, at the key that gave them",
    "[netfile][requant]") {
    const TempDir d("requant_range");
    const std::string f = d.path("net.yaml");
    // conv 3x3, 2 outputs on 8x8x1; every weight 127: acc up to 255 x 127 x 9 = 291465.
    const std::string conv = kHead + "  - {name: c, op: conv, out_c: 2, kernel: 3, weights: ";
    d.write("w.npy", npy("|i1", {2, 3, 3, 1}, std::vector<int8_t>(18, 127)));
    d.write("lambda.npy", npy("<i8", {2}, std::vector<int64_t>{0, 0}));
    d.write("k.npy", npy("<i8", {2}, std::vector<int64_t>{1, int64_t(1) << 10}));
    CHECK(error_of(d, conv + "w.npy, k: k.npy, lambda: lambda.npy, shift: 9}\n").empty()); // 2 x 291465
    d.write("k.npy", npy("<i8", {2}, std::vector<int64_t>{1, int64_t(1) << 40}));
    CHECK_THAT(
        error_of(d, conv + "w.npy, k: k.npy, lambda: lambda.npy, shift: 9}\n"),
        Equals(f + ":6: layers[0].k: " + d.path("k.npy") +
               ": layer c (ConvBNRelu0): channel 1: k 1099511627776, lambda 0: (k x "
               "acc + lambda) >> 9 reaches 625916321464320 at acc = 291465, beyond the int32 whose low "
               "32 bits the kernels clip (ref clips the whole value); the simulated kernels and "
               "ref::requant_bn would disagree (kernels/ref/requant_range.h)"));
    // The same constants in a DORY blob: the error is at weights, which names the blob.
    std::string blob(18, char(127));
    for (int64_t v : {int64_t(1), int64_t(1) << 40, int64_t(0), int64_t(0)})
        blob.append(reinterpret_cast<const char*>(&v), 8); // little-endian host
    d.write("c.hex", blob);
    CHECK_THAT(error_of(d, conv + "c.hex, shift: 9}\n"),
               Contains(f + ":6: layers[0].weights: " + d.path("c.hex") +
                        ": layer c (ConvBNRelu0): channel 1: k 1099511627776"));
}
