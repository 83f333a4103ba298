// kernels/onnx: DORY's three NEMO examples (data/dory-examples) imported, run with ref::infer and compared
// with every out_layerN.txt bit for bit; and bad graphs, built by editing a loaded model, each with its
// message.
#include <catch2/catch.hpp>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <onnx/onnx_pb.h>

#include "kernels/onnx/onnx_import.h"
#include "kernels/ref/dory_text.h"
#include "kernels/ref/infer.h"
#include "tests/fuzz/onnx_seed_model.h"

using namespace gap8;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string kExamples = GAP8SIM_SOURCE_DIR "/data/dory-examples";

std::string model_path(const std::string& net) {
    const std::string p = fmt::format("{}/{}/model_int.onnx", kExamples, net);
    REQUIRE(std::filesystem::exists(p)); // the project ships the data: a missing file fails, never skips
    return p;
}

std::string layer_text(const net::Layer& l) {
    const net::Window& w = l.win;
    return fmt::format("{} {} {} {}x{}x{} -> {}x{}x{} k{}x{} s{}x{} p{},{},{},{} g{} in{} in2{}{}",
                       l.dory_name, l.name, net::op_name(l.op), l.in.h, l.in.w, l.in.c, l.out.h, l.out.w,
                       l.out.c, w.kh, w.kw, w.sh, w.sw, w.pt, w.pb, w.pl, w.pr, l.groups, l.input, l.input2,
                       l.op == net::Op::Linear ? (l.out_int32 ? " int32" : " uint8") : "");
}

/// Imports `net`, runs it on its input.txt and compares every layer with out_layerN.txt.
void check_against_dory(const std::string& name, int bn_bits, size_t layers) {
    const onnx_import::ImportedModel m = onnx_import::import_onnx(model_path(name), {bn_bits});
    REQUIRE(m.net.id == name);
    REQUIRE(m.net.layers.size() == layers);
    const std::string dir = fmt::format("{}/{}", kExamples, name);
    const ref::Tensor input = ref::read_dory_input(fmt::format("{}/input.txt", dir), m.net.input);
    const ref::InferResult r = ref::infer(m.net, m.params, input);
    for (size_t i = 0; i < layers; ++i) {
        const net::Layer& l = m.net.layers[i];
        INFO(name << " layer " << i << ": " << layer_text(l));
        const std::vector<int32_t> want =
            ref::read_dory_expected(fmt::format("{}/out_layer{}.txt", dir, i), l);
        std::vector<int32_t> got;
        if (l.op == net::Op::Linear && l.out_int32)
            got = r.layers[i].raw;
        else
            got.assign(r.layers[i].out.data.begin(), r.layers[i].out.data.end());
        REQUIRE(got.size() == want.size());
        size_t diff = 0, first = got.size();
        for (size_t k = 0; k < got.size(); ++k)
            if (got[k] != want[k]) {
                if (!diff) first = k;
                ++diff;
            }
        INFO(diff << " values differ; the first at " << first);
        CHECK(diff == 0);
    }
}

::onnx::ModelProto load(const std::string& net) {
    ::onnx::ModelProto m;
    std::ifstream f(model_path(net), std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    REQUIRE(m.ParseFromString(ss.str()));
    return m;
}

std::string import_error(const ::onnx::ModelProto& m, int bn_bits = 64) {
    const std::string bytes = m.SerializeAsString();
    try {
        onnx_import::import_onnx_bytes({reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()},
                                       "bad.onnx", {bn_bits});
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    FAIL("the import succeeded");
    return {};
}

::onnx::NodeProto* find_node(::onnx::ModelProto& m, const std::string& output) {
    for (auto& n : *m.mutable_graph()->mutable_node())
        if (n.output_size() && n.output(0) == output) return &n;
    FAIL("no node writes " << output);
    return nullptr;
}

::onnx::TensorProto* find_init(::onnx::ModelProto& m, const std::string& name) {
    for (auto& t : *m.mutable_graph()->mutable_initializer())
        if (t.name() == name) return &t;
    FAIL("no initializer " << name);
    return nullptr;
}

/// Inserts a one-input node of `op` reading `from` before the node that reads it (renamed to read the new
/// node's output).
void insert_after(::onnx::ModelProto& m, const std::string& from, const std::string& op) {
    auto* nodes = m.mutable_graph()->mutable_node();
    int reader = -1;
    for (int i = 0; i < nodes->size() && reader < 0; ++i)
        for (auto& in : *nodes->Mutable(i)->mutable_input())
            if (in == from) {
                in = fmt::format("{}_x", from);
                reader = i;
            }
    REQUIRE(reader >= 0);
    ::onnx::NodeProto n;
    n.set_op_type(op);
    n.add_input(from);
    n.add_output(fmt::format("{}_x", from));
    nodes->Add(std::move(n));
    for (int i = nodes->size() - 1; i > reader; --i)
        nodes->SwapElements(i, i - 1);
}

} // namespace

TEST_CASE("ONNX import: dscnn_test folds Pad, depthwise convs, biases and the average pool, bit-exact",
          "[onnx]") {
    const onnx_import::ImportedModel m = onnx_import::import_onnx(model_path("dscnn_test"), {64});
    REQUIRE(m.net.layers.size() == 11);
    REQUIRE(m.net.input == net::Shape{49, 10, 1});
    const net::Layer& c0 = m.net.layers[0];
    CHECK(c0.dory_name == "ConvBNRelu0");
    CHECK(c0.name == "conv1");
    CHECK(c0.in == net::Shape{49, 10, 1});
    CHECK(c0.win == net::Window{10, 4, 2, 2, 5, 5, 1, 1});
    CHECK(c0.out == net::Shape{25, 5, 64});
    for (int i = 1; i <= 8; ++i) {
        const net::Layer& l = m.net.layers[size_t(i)];
        INFO(layer_text(l));
        CHECK(l.op == net::Op::Conv);
        CHECK(l.depthwise() == (i % 2 == 1));
        CHECK(l.dory_name == fmt::format("{}{}", i % 2 ? "ConvDWBNRelu" : "ConvBNRelu", i));
        CHECK(l.win == (i % 2 ? net::Window::square(3, 1, 1) : net::Window::square(1, 1, 0)));
        CHECK(l.out == net::Shape{25, 5, 64});
        CHECK(l.input == i - 1);
        CHECK(l.bn_bits == 64);
    }
    const net::Layer& pool = m.net.layers[9];
    CHECK(pool.op == net::Op::AvgPool);
    CHECK(pool.dory_name == "AvgPool9");
    CHECK(pool.win == net::Window{25, 5, 1, 1, 0, 0, 0, 0});
    CHECK(pool.out == net::Shape{1, 1, 64});
    CHECK(m.params.layers[9].avg_mul == 125 * 33);
    CHECK(m.params.layers[9].shift == 12);
    const net::Layer& fc = m.net.layers[10];
    CHECK(fc.op == net::Op::Linear);
    CHECK(fc.dory_name == "MatMul10");
    CHECK(fc.name == "fc1");
    CHECK(fc.out_int32);
    CHECK(fc.bias);
    CHECK(fc.out == net::Shape{1, 1, 10});
    // The conv biases (127) are in lambda: lambda' = (lambda + kappa*127)*outmul.
    CHECK(m.params.layers[0].shift == 24);
    CHECK(m.params.layers[1].shift == 21);
    REQUIRE(m.notes.size() == 2);
    CHECK_THAT(m.notes[0], Contains("LogSoftmax"));
    CHECK_THAT(m.notes[1], Contains("2097151 -> 2^21"));
    check_against_dory("dscnn_test", 64, 11);
}

TEST_CASE("ONNX import: PenguiNet_32 (32-bit k/lambda, max-pool, Gemm with bias), bit-exact", "[onnx]") {
    const onnx_import::ImportedModel m = onnx_import::import_onnx(model_path("PenguiNet_32"), {32});
    REQUIRE(m.net.layers.size() == 9);
    REQUIRE(m.net.input == net::Shape{96, 160, 1});
    const std::vector<std::string> want = {
        "ConvBNRelu0 conv conv 96x160x1 -> 48x80x32 k5x5 s2x2 p2,2,2,2 g1 in-1 in2-1",
        "MaxPool1 maxpool1 maxpool 48x80x32 -> 24x40x32 k2x2 s2x2 p0,0,0,0 g1 in0 in2-1",
        "ConvBNRelu2 layer1.conv1 conv 24x40x32 -> 12x20x32 k3x3 s2x2 p1,1,1,1 g1 in1 in2-1",
        "ConvBNRelu3 layer1.conv2 conv 12x20x32 -> 12x20x32 k3x3 s1x1 p1,1,1,1 g1 in2 in2-1",
        "ConvBNRelu4 layer2.conv1 conv 12x20x32 -> 6x10x64 k3x3 s2x2 p1,1,1,1 g1 in3 in2-1",
        "ConvBNRelu5 layer2.conv2 conv 6x10x64 -> 6x10x64 k3x3 s1x1 p1,1,1,1 g1 in4 in2-1",
        "ConvBNRelu6 layer3.conv1 conv 6x10x64 -> 3x5x128 k3x3 s2x2 p1,1,1,1 g1 in5 in2-1",
        "ConvBNRelu7 layer3.conv2 conv 3x5x128 -> 3x5x128 k3x3 s1x1 p1,1,1,1 g1 in6 in2-1",
        "MatMul8 fc linear 3x5x128 -> 1x1x4 k1x1 s1x1 p0,0,0,0 g1 in7 in2-1 int32",
    };
    for (size_t i = 0; i < want.size(); ++i)
        CHECK(layer_text(m.net.layers[i]) == want[i]);
    CHECK(m.net.layers[8].bias);
    for (const auto& l : m.net.layers)
        CHECK(l.bn_bits == 32);
    REQUIRE(!m.notes.empty());
    CHECK_THAT(m.notes[0], Contains("Gather") && Contains("Unsqueeze") && Contains("MatMul8"));
    check_against_dory("PenguiNet_32", 32, 9);
}

TEST_CASE("ONNX import: Residual_connection_test_1 (requantised add, MatMul, Sigmoid left to the host), "
          "bit-exact",
          "[onnx]") {
    const onnx_import::ImportedModel m =
        onnx_import::import_onnx(model_path("Residual_connection_test_1"), {32});
    REQUIRE(m.net.layers.size() == 8);
    REQUIRE(m.net.input == net::Shape{200, 200, 1});
    const std::vector<std::string> want = {
        "ConvBNRelu0 first_conv conv 200x200x1 -> 100x100x16 k5x5 s2x2 p2,2,2,2 g1 in-1 in2-1",
        "ConvBNRelu1 conv_2 conv 100x100x16 -> 50x50x16 k3x3 s2x2 p1,1,1,1 g1 in0 in2-1",
        "ConvBNRelu2 conv_3 conv 50x50x16 -> 25x25x16 k3x3 s2x2 p1,1,1,1 g1 in1 in2-1",
        "ConvBNRelu3 resblock1.conv1 conv 25x25x16 -> 25x25x16 k3x3 s1x1 p1,1,1,1 g1 in2 in2-1",
        "ConvBNRelu4 resblock1.conv2 conv 25x25x16 -> 25x25x16 k3x3 s1x1 p1,1,1,1 g1 in3 in2-1",
        "AddRelu5 add5 add 25x25x16 -> 25x25x16 k1x1 s1x1 p0,0,0,0 g1 in4 in22",
        "ConvBNRelu6 conv_5 conv 25x25x16 -> 25x25x16 k3x3 s1x1 p1,1,1,1 g1 in5 in2-1",
        "MatMul7 linear7 linear 25x25x16 -> 1x1x2 k1x1 s1x1 p0,0,0,0 g1 in6 in2-1 int32",
    };
    for (size_t i = 0; i < want.size(); ++i)
        CHECK(layer_text(m.net.layers[i]) == want[i]);
    CHECK(m.params.layers[5].add_m1 == 32);
    CHECK(m.params.layers[5].add_m2 == 32);
    CHECK(m.params.layers[5].shift == 5);
    REQUIRE(!m.notes.empty());
    CHECK_THAT(m.notes[0], Contains("Sigmoid"));
    check_against_dory("Residual_connection_test_1", 32, 8);
}

TEST_CASE("ONNX import: the file reader and the id", "[onnx]") {
    const std::string p = model_path("dscnn_test");
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string bytes = ss.str();
    const auto a = onnx_import::import_onnx(p, {64});
    const auto b = onnx_import::import_onnx_bytes(
        {reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()}, "x/kws.onnx", {64});
    CHECK(b.net.id == "kws");
    REQUIRE(a.net.layers.size() == b.net.layers.size());
    for (size_t i = 0; i < a.net.layers.size(); ++i) {
        CHECK(layer_text(a.net.layers[i]) == layer_text(b.net.layers[i]));
        CHECK(a.params.layers[i].weights == b.params.layers[i].weights);
        CHECK(a.params.layers[i].k == b.params.layers[i].k);
        CHECK(a.params.layers[i].lambda == b.params.layers[i].lambda);
    }
    CHECK_THROWS_WITH(onnx_import::import_onnx("/nonexistent/m.onnx", {64}),
                      StartsWith("/nonexistent/m.onnx: cannot open"));
    CHECK_THROWS_WITH(onnx_import::import_onnx(kExamples, {64}), Contains("is a directory"));
}

TEST_CASE("ONNX import errors: truncated, not a model, wrong opset, bn_bits", "[onnx]") {
    const std::string bytes = load("dscnn_test").SerializeAsString();
    auto err = [](const std::string& b, int bits = 64) {
        try {
            onnx_import::import_onnx_bytes({reinterpret_cast<const uint8_t*>(b.data()), b.size()}, "bad.onnx",
                                           {bits});
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(err(bytes.substr(0, bytes.size() / 2)), StartsWith("bad.onnx: not an ONNX model"));
    CHECK_THAT(err(bytes.substr(0, 1000)), StartsWith("bad.onnx: not an ONNX model"));
    CHECK_THAT(err("hello, world"), StartsWith("bad.onnx: not an ONNX model"));
    CHECK_THAT(err(""), StartsWith("bad.onnx: not an ONNX model"));
    CHECK_THAT(err(bytes, 16), Contains("bn_bits 16: 32 or 64"));
    CHECK(err(bytes, 32) == "no error"); // dscnn_test's constants happen to fit int32 too
    auto m = load("dscnn_test");
    {
        // kappa 10^9 times the output multiplier 3: k does not fit int32, and does fit int64.
        auto m2 = load("dscnn_test");
        auto* k = find_init(m2, "bn1.kappa");
        std::string raw = k->raw_data();
        const float big = 1e9f;
        std::memcpy(raw.data(), &big, 4);
        k->set_raw_data(raw);
        CHECK(import_error(m2, 32) == "bad.onnx: layer ConvBNRelu0 (conv1): constant 3000000000 of channel 0 "
                                      "does not fit int32 (bn_bits 32)");
        const std::string b2 = m2.SerializeAsString();
        CHECK(onnx_import::import_onnx_bytes({reinterpret_cast<const uint8_t*>(b2.data()), b2.size()},
                                             "ok.onnx", {64})
                  .params.layers[0]
                  .k[0] == 3000000000);
        // kappa 10^15: k x acc >> d no longer fits the int32 whose low bits the kernels clip: refused, with
        // the layer and the channel.
        const float huge = 1e15f;
        std::memcpy(raw.data(), &huge, 4);
        k->set_raw_data(raw);
        CHECK_THAT(import_error(m2, 64),
                   StartsWith("bad.onnx: layer ConvBNRelu0 (conv1): channel 0: k "
                              "2999999960973312, lambda ") &&
                       Contains("the simulated kernels and ref::requant_bn would disagree"));
    }
    m.mutable_opset_import(0)->set_version(13);
    CHECK_THAT(import_error(m), Contains("bad.onnx: opset 13: only ai.onnx opsets 7..11 are read"));
    m.mutable_opset_import(0)->set_version(6);
    CHECK_THAT(import_error(m), Contains("opset 6: only ai.onnx opsets 7..11"));
    m.clear_opset_import();
    CHECK_THAT(import_error(m), Contains("no ai.onnx opset"));
}

TEST_CASE("ONNX import errors: unsupported ops and patterns name the node, its index and the previous layer",
          "[onnx]") {
    {
        auto m = load("dscnn_test");
        insert_after(m, "89", "Relu"); // between ConvBNRelu0's Clip and the next Pad
        const std::string e = import_error(m);
        CHECK_THAT(
            e, StartsWith("bad.onnx: node with output '89_x' (Relu, node #12 of the graph): unsupported op "
                          "Relu; previous layer: ConvBNRelu0 (conv1); supported: Conv"));
    }
    {
        auto m = load("PenguiNet_32");
        insert_after(m, "85", "Transpose");
        find_node(m, "85_x")->set_name("t1");
        CHECK_THAT(import_error(m, 32), Contains("node 't1' (Transpose, node #") &&
                                            Contains("unsupported op Transpose; previous layer: ConvBNRelu3 "
                                                     "(layer1.conv2)"));
    }
    {
        auto m = load("dscnn_test");
        auto* clip = find_node(m, "89");
        for (auto& a : *clip->mutable_attribute())
            if (a.name() == "max") a.set_f(127);
        CHECK_THAT(import_error(m),
                   Contains("(Clip, node #11 of the graph): Clip(0, 127): only Clip(0, 255)") &&
                       Contains("previous layer: none (the network input)"));
    }
    {
        // Without the Div, the requantisation pattern is broken.
        auto m = load("dscnn_test");
        find_node(m, "88")->set_input(0, "85");
        m.mutable_graph()->mutable_node()->DeleteSubrange(9, 1);
        CHECK_THAT(import_error(m), Contains("(Clip, node #10 of the graph): expected Div(2^d) in the "
                                             "requantisation; previous layer: none"));
    }
    {
        // A Sigmoid in the middle: what reads it is a layer after a node left to the host.
        auto m = load("PenguiNet_32");
        insert_after(m, "105", "Sigmoid");
        CHECK_THAT(import_error(m, 32),
                   Contains("(Conv, node #") && Contains("a layer after a node left to the host"));
    }
    {
        // A divisor that is not a power of two.
        auto m = load("dscnn_test");
        auto* c = find_node(m, "98")->mutable_attribute(0)->mutable_t();
        const int64_t d = 3000000;
        c->set_raw_data(std::string(reinterpret_cast<const char*>(&d), 8));
        CHECK_THAT(import_error(m),
                   Contains("(Div, node #") && Contains("divisor 3000000 is not a power of two"));
    }
}

TEST_CASE("ONNX import errors: shapes, non-integer weights, absurd dimensions, missing inputs", "[onnx]") {
    {
        // conv3 (1x1, 64 -> 64) given 32 input channels.
        auto m = load("dscnn_test");
        auto* w = find_init(m, "conv3.weight");
        w->set_dims(1, 32);
        w->set_raw_data(w->raw_data().substr(0, 64 * 32 * 4));
        CHECK_THAT(import_error(m),
                   Contains("(Conv, node #") &&
                       Contains("weights 'conv3.weight' have 32 input channels, the input has 64"));
    }
    {
        auto m = load("dscnn_test");
        auto* w = find_init(m, "fc1.weight");
        w->set_dims(1, 32);
        w->set_raw_data(w->raw_data().substr(0, 10 * 32 * 4));
        CHECK_THAT(import_error(m), Contains("(Gemm, node #") &&
                                        Contains("weights 'fc1.weight' take 32 inputs, the flattened input "
                                                 "64x1x1 has 64"));
    }
    {
        auto m = load("dscnn_test");
        auto* k = find_init(m, "bn2.kappa");
        k->set_dims(1, 32);
        k->set_raw_data(k->raw_data().substr(0, 32 * 4));
        CHECK_THAT(import_error(m), Contains("the kappa has 32 elements for 64 channels"));
    }
    {
        auto m = load("dscnn_test");
        auto* w = find_init(m, "conv1.weight");
        const float half = 0.5f;
        std::string raw = w->raw_data();
        std::memcpy(raw.data() + 12, &half, 4);
        w->set_raw_data(raw);
        CHECK_THAT(import_error(m), StartsWith("bad.onnx: initializer 'conv1.weight': element 3 is 0.5: the "
                                               "integerized graph's constants must be integers"));
    }
    {
        auto m = load("dscnn_test");
        auto* w = find_init(m, "conv1.weight");
        const float big = 300;
        std::string raw = w->raw_data();
        std::memcpy(raw.data(), &big, 4);
        w->set_raw_data(raw);
        CHECK_THAT(import_error(m), Contains("weight 300 of 'conv1.weight' does not fit int8"));
    }
    {
        auto m = load("dscnn_test");
        m.mutable_graph()
            ->mutable_input(0)
            ->mutable_type()
            ->mutable_tensor_type()
            ->mutable_shape()
            ->mutable_dim(2)
            ->set_dim_value(100000);
        CHECK_THAT(import_error(m), Contains("graph input 'input.1': dimension 100000 out of 1..65535"));
    }
    {
        // A tensor that claims 65535^3 elements with no data: refused before anything is allocated.
        auto m = load("dscnn_test");
        auto* w = find_init(m, "conv1.weight");
        w->clear_dims();
        for (int i = 0; i < 3; ++i)
            w->add_dims(65535);
        CHECK_THAT(import_error(m), Contains("initializer 'conv1.weight': more than 16777216 elements"));
        w->clear_dims();
        w->add_dims(0);
        CHECK_THAT(import_error(m), Contains("initializer 'conv1.weight': dimension 0 out of 1..65535"));
        w->clear_dims();
        w->add_dims(64);
        CHECK_THAT(import_error(m),
                   Contains("initializer 'conv1.weight': 64 elements in its shape, 2560 given"));
    }
    {
        // An input of 65535x65535 is more than a tensor may hold.
        auto m = load("dscnn_test");
        auto* s = m.mutable_graph()->mutable_input(0)->mutable_type()->mutable_tensor_type()->mutable_shape();
        s->mutable_dim(2)->set_dim_value(65535);
        s->mutable_dim(3)->set_dim_value(65535);
        CHECK_THAT(import_error(m), Contains("more than 16777216 elements"));
    }
    {
        auto m = load("dscnn_test");
        find_node(m, "80")->set_input(0, "nowhere");
        CHECK_THAT(import_error(m),
                   StartsWith("bad.onnx: node with output '80' (Conv, node #2 of the graph): "
                              "missing input 'nowhere': no node, initializer or graph input "
                              "produces it"));
    }
    {
        auto m = load("dscnn_test");
        find_node(m, "80")->set_input(1, "conv1.weights");
        CHECK_THAT(import_error(m), Contains("missing input 'conv1.weights'"));
    }
    {
        // Nodes out of order.
        auto m = load("dscnn_test");
        m.mutable_graph()->mutable_node()->SwapElements(0, 1);
        CHECK_THAT(import_error(m), Contains("input '78' is produced only by a later node (#1)"));
    }
    {
        // A non-zero pad.
        auto m = load("dscnn_test");
        for (auto& a : *find_node(m, "78")->mutable_attribute())
            if (a.name() == "value") a.set_f(1);
        CHECK_THAT(import_error(m), Contains("(Pad, node #0 of the graph): pad value 1: only zero pads"));
    }
    {
        // A grouped conv that is not depthwise.
        auto m = load("dscnn_test");
        for (auto& a : *find_node(m, "92")->mutable_attribute())
            if (a.name() == "group") a.set_i(2);
        CHECK_THAT(import_error(m), Contains("group 2 with 64 input and 64 output channels"));
    }
}

TEST_CASE("ONNX import: more than 64 layers is refused", "[onnx]") {
    // PenguiNet's layer1.conv2 repeated (32 -> 32 channels, 3x3 s1): the 65th layer fails.
    auto m = load("PenguiNet_32");
    auto* g = m.mutable_graph();
    int first = -1, last = -1;
    for (int i = 0; i < g->node_size(); ++i) {
        if (g->node(i).output(0) == "76") first = i;
        if (g->node(i).output(0) == "85") last = i;
    }
    REQUIRE(first > 0);
    std::vector<::onnx::NodeProto> block(g->node().begin() + first, g->node().begin() + last + 1);
    std::vector<::onnx::NodeProto> rest(g->node().begin() + last + 1, g->node().end());
    g->mutable_node()->DeleteSubrange(last + 1, g->node_size() - last - 1);
    std::string prev = "85";
    for (int r = 0; r < 60; ++r) {
        for (auto n : block) {
            for (auto& in : *n.mutable_input())
                if (in == "75")
                    in = prev;
                else if (!in.empty() && std::isdigit(static_cast<unsigned char>(in[0])))
                    in += fmt::format("_{}", r);
            for (auto& o : *n.mutable_output())
                o += fmt::format("_{}", r);
            *g->add_node() = n;
        }
        prev = fmt::format("85_{}", r);
    }
    for (auto n : rest) {
        for (auto& in : *n.mutable_input())
            if (in == "85") in = prev;
        *g->add_node() = n;
    }
    CHECK_THAT(import_error(m, 32), Contains("more than 64 layers"));
}

TEST_CASE("ONNX import: every pattern on a small graph, opsets 9 and 11", "[onnx]") {
    for (int opset : {9, 11}) {
        INFO("opset " << opset);
        const std::string bytes = test::onnx_seed_model(opset).SerializeAsString();
        REQUIRE(bytes.size() < 4096); // the fuzz runs' -max_len
        const auto m = onnx_import::import_onnx_bytes(
            {reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()}, "seeds/small.onnx", {32});
        CHECK(m.net.id == "small");
        const std::vector<std::string> want = {
            "ConvBNRelu0 c1 conv 6x6x2 -> 6x6x4 k3x3 s1x1 p1,1,1,1 g1 in-1 in2-1",
            "MaxPool1 maxpool1 maxpool 6x6x4 -> 3x3x4 k2x2 s2x2 p0,0,0,0 g1 in0 in2-1",
            "ConvDWBNRelu2 dw conv 3x3x4 -> 3x3x4 k3x3 s1x1 p1,1,1,1 g4 in1 in2-1",
            "AddRelu3 add3 add 3x3x4 -> 3x3x4 k1x1 s1x1 p0,0,0,0 g1 in2 in21",
            "AvgPool4 avgpool4 avgpool 3x3x4 -> 1x1x4 k3x3 s1x1 p0,0,0,0 g1 in3 in2-1",
            "MatMul5 fc linear 1x1x4 -> 1x1x3 k1x1 s1x1 p0,0,0,0 g1 in4 in2-1 uint8",
            "MatMul6 out linear 1x1x3 -> 1x1x2 k1x1 s1x1 p0,0,0,0 g1 in5 in2-1 int32",
        };
        REQUIRE(m.net.layers.size() == want.size());
        for (size_t i = 0; i < want.size(); ++i)
            CHECK(layer_text(m.net.layers[i]) == want[i]);
        const auto& p = m.params.layers;
        // k = kappa*outmul, lambda' = (lambda + kappa*bias)*outmul; 255 read as 2^8.
        CHECK(p[0].k == std::vector<int64_t>{21, 35, 14, 28});
        CHECK(p[0].lambda == std::vector<int64_t>{721, -420, 2842, 0});
        CHECK(p[0].shift == 8);
        CHECK(p[2].k == std::vector<int64_t>{3, 3, 3, 3});
        CHECK(p[2].lambda == std::vector<int64_t>{0, 0, 0, 0});
        CHECK(p[2].shift == 4);
        CHECK((p[3].add_m1 == 24 && p[3].add_m2 == 40 && p[3].shift == 6));
        CHECK((p[4].avg_mul == 45 && p[4].shift == 3));
        CHECK(p[5].k == std::vector<int64_t>{2, 3, 4});
        CHECK(p[5].lambda == std::vector<int64_t>{14, 200, 26});
        CHECK(p[5].shift == 2);
        CHECK(p[6].weights == std::vector<int8_t>{1, -3, 5, 2, 4, -6}); // MatMul [Nin][Nout] -> [Nout][Nin]
        CHECK(p[6].bias.empty());
        REQUIRE(m.notes.size() == 2);
        CHECK_THAT(m.notes[0], Contains("Sigmoid after MatMul6"));
        CHECK_THAT(m.notes[1], Contains("255 -> 2^8"));
        ref::Tensor input(m.net.input);
        for (size_t k = 0; k < input.data.size(); ++k)
            input.data[k] = uint8_t(k * 7);
        CHECK(ref::infer(m.net, m.params, input).outputs.size() == 2);
    }
}

TEST_CASE("ONNX import errors: add operands, a Linear's int8 bias, a raw Linear before other layers",
          "[onnx]") {
    {
        // The add's second operand read before the max-pool: 6x6x4 against 3x3x4.
        auto m = test::onnx_seed_model(9);
        auto* g = m.mutable_graph();
        std::string before_pool, pooled;
        for (const auto& n : g->node())
            if (n.op_type() == "MaxPool") before_pool = n.input(0), pooled = n.output(0);
        for (auto& n : *g->mutable_node())
            if (n.op_type() == "Mul" && n.input(0) == pooled) n.set_input(0, before_pool);
        CHECK_THAT(import_error(m, 32),
                   Contains("(Add, node #") && Contains("operands 3x3x4 and 6x6x4 differ"));
    }
    {
        auto m = load("dscnn_test");
        auto* b = find_init(m, "fc1.bias");
        std::string raw = b->raw_data();
        const float big = 200;
        std::memcpy(raw.data() + 4, &big, 4);
        b->set_raw_data(raw);
        CHECK_THAT(import_error(m),
                   Contains("(Gemm, node #") && Contains("bias 200 of 'fc1.bias' does not fit int8"));
    }
    {
        // The seed model's last MatMul (raw int32) read by one more layer: a Gemm on int32 values.
        auto m = test::onnx_seed_model(9);
        auto* g = m.mutable_graph();
        auto* sig = g->mutable_node(g->node_size() - 1);
        REQUIRE(sig->op_type() == "Sigmoid");
        sig->set_op_type("MatMul");
        sig->add_input("out.weight");
        CHECK_THAT(import_error(m, 32),
                   Contains("(MatMul, node #") && Contains("its input is the raw int32 output of a Linear"));
    }
}

TEST_CASE(
    "ONNX import: Mul(kappa) Add(lambda) Div Floor Clip without an output multiplier (Quantlab's chain)",
    "[onnx]") {
    // The seed model's first requantisation without its Mul(7), and a Floor before the Clip.
    auto m = test::onnx_seed_model(9);
    auto* nodes = m.mutable_graph()->mutable_node();
    int mul = -1;
    for (int i = 0; i < nodes->size() && mul < 0; ++i)
        if (nodes->Get(i).op_type() == "Mul" && i > 0 && nodes->Get(i - 1).op_type() == "Constant" &&
            nodes->Get(i - 2).op_type() == "Cast")
            mul = i;
    REQUIRE(mul > 0);
    const std::string in = nodes->Get(mul).input(0), out = nodes->Get(mul).output(0);
    for (auto& n : *nodes)
        for (auto& x : *n.mutable_input())
            if (x == out) x = in;
    nodes->DeleteSubrange(mul, 1);
    for (int i = 0; i < nodes->size(); ++i)
        if (nodes->Get(i).op_type() == "Clip") {
            ::onnx::NodeProto floor;
            floor.set_op_type("Floor");
            floor.add_input(nodes->Get(i).input(0));
            floor.add_output("floored");
            nodes->Mutable(i)->set_input(0, "floored");
            nodes->Add(std::move(floor));
            for (int k = nodes->size() - 1; k > i; --k)
                nodes->SwapElements(k, k - 1);
            break;
        }
    const std::string bytes = m.SerializeAsString();
    const auto r = onnx_import::import_onnx_bytes(
        {reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()}, "q.onnx", {32});
    CHECK(r.params.layers[0].k == std::vector<int64_t>{3, 5, 2, 4});
    CHECK(r.params.layers[0].lambda == std::vector<int64_t>{103, -60, 406, 0});
    CHECK(r.params.layers[0].shift == 8);
}
