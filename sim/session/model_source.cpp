#include "sim/session/model_source.h"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "kernels/netfile/netfile.h"
#include "kernels/onnx/onnx_import.h"
#include "kernels/ref/dory_text.h"
#include "kernels/ref/input_file.h"
#include "kernels/ref/pgm.h"

namespace gap8::session {

namespace {

std::string extension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

/// splitmix64: the synthetic input's bytes.
uint64_t mix(uint64_t& s) {
    uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

} // namespace

bool is_onnx(const std::string& path) { return extension(path) == ".onnx"; }

std::shared_ptr<const run::ModelNetwork> load_model(const std::string& path, int bn_bits) {
    auto m = std::make_shared<run::ModelNetwork>();
    m->file = path;
    const std::string ext = extension(path);
    if (ext == ".onnx") {
        onnx_import::ImportedModel im = onnx_import::import_onnx(path, {.bn_bits = bn_bits});
        m->net = std::move(im.net);
        m->params = std::move(im.params);
    } else if (ext == ".yaml" || ext == ".yml") {
        netfile::NetworkFile nf = netfile::read_network_file(path);
        m->net = std::move(nf.net);
        m->params = std::move(nf.params);
        // A family file gives the variant's id (kernels/netfile/README.md); any other network is not one.
        m->net.family = m->net.id == net::variant_id(m->net.variant);
    } else {
        throw std::runtime_error(
            fmt::format("--model {}: an integerized ONNX graph (*.onnx) or a network file (*.yaml) is read, "
                        "not '{}'",
                        path, ext.empty() ? "a file without an extension" : ext));
    }
    return m;
}

ref::Tensor load_model_input(const std::string& spec, const net::Shape& shape, uint64_t seed) {
    if (spec == "synthetic") {
        ref::Tensor t(shape);
        uint64_t s = seed ^ 0x6761703873696dull; // "gap8sim"
        for (uint8_t& b : t.data)
            b = uint8_t(mix(s) >> 56);
        return t;
    }
    const std::string ext = extension(spec);
    if (ext == ".txt") return ref::read_dory_input(spec, shape);
    if (ext == ".pgm") {
        if (shape.c != 1)
            throw std::runtime_error(
                fmt::format("--input {}: a PGM has one channel, the network's input has {}", spec, shape.c));
        ref::Tensor t = ref::read_pgm(spec);
        if (!(t.shape == shape))
            throw std::runtime_error(fmt::format("--input {}: the image is {}x{}, the network takes {}x{}",
                                                 spec, t.shape.w, t.shape.h, shape.w, shape.h));
        return t;
    }
    // A raw tensor: exactly H*W*C bytes (one more is read, so a longer file or a pipe is refused bounded).
    ref::Tensor t(shape);
    ref::InputFile f(spec, "a raw input tensor");
    std::string bytes;
    f.read_into(bytes, t.data.size() + 1);
    if (bytes.size() != t.data.size())
        throw std::runtime_error(fmt::format(
            "--input {}: {} bytes, but the network's {}x{}x{} input (HWC uint8) is {} bytes (a raw tensor; "
            "*.txt is read as DORY's input.txt, *.pgm as an image)",
            spec,
            bytes.size() > t.data.size() ? fmt::format("more than {}", t.data.size())
                                         : std::to_string(bytes.size()),
            shape.h, shape.w, shape.c, t.data.size()));
    std::copy(bytes.begin(), bytes.end(), t.data.begin());
    return t;
}

std::vector<std::vector<int64_t>> load_expected(const std::string& dir, const net::Network& net) {
    if (!std::filesystem::is_directory(dir))
        throw std::runtime_error(
            fmt::format("--expected {}: not a folder (DORY's out_layerN.txt files)", dir));
    std::vector<std::vector<int64_t>> out;
    for (size_t i = 0; i < net.layers.size(); ++i) {
        const std::vector<int32_t> v =
            ref::read_dory_expected(fmt::format("{}/out_layer{}.txt", dir, i), net.layers[i]);
        out.emplace_back(v.begin(), v.end());
    }
    return out;
}

} // namespace gap8::session
