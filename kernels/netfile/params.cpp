#include "kernels/netfile/params.h"

#include <filesystem>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "kernels/netfile/npy.h"
#include "kernels/ref/image.h"
#include "kernels/ref/input_file.h"
#include "kernels/ref/requant_range.h"
#include "kernels/weights/synthetic.h"
#include "sim/config/located_error.h"

namespace gap8::netfile {

namespace {

/// A path of the network file: relative to its folder.
std::string relative_to(const std::string& file, const std::string& value) {
    const std::filesystem::path p(value);
    if (p.is_absolute()) return value;
    return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

std::string layer_text(const net::Layer& l) { return fmt::format("layer {} ({})", l.name, l.dory_name); }

int64_t le_int(const char* p, int bytes) {
    uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i)
        v = (v << 8) | static_cast<unsigned char>(p[i]);
    if (bytes < 8 && (v >> (bytes * 8 - 1)) & 1) v |= ~uint64_t(0) << (bytes * 8);
    return int64_t(v);
}

/// The bytes of a DORY blob: int8 weights, then k and lambda (bn_bits / 8 bytes each) when the layer has
/// them. A regular file's size is checked before it is read; a pipe is read up to one byte more.
std::string read_blob(const std::string& path, const net::Layer& l) {
    const int64_t want = l.weights_bytes() + l.constants_bytes();
    const std::string contents = l.has_constants()
                                     ? fmt::format("{} int8 weights + {} bytes of int{} k and lambda",
                                                   l.weights_bytes(), l.constants_bytes(), l.bn_bits)
                                     : std::string("int8 weights only");
    const auto wrong = [&](const std::string& size) {
        return std::runtime_error(fmt::format("{}: {} bytes, but {} needs a blob of {} ({})", path, size,
                                              layer_text(l), want, contents));
    };
    ref::InputFile file(path, "a DORY weight blob");
    if (file.size_bytes() >= 0 && file.size_bytes() != want)
        throw wrong(fmt::format("{}", file.size_bytes()));
    std::string blob;
    file.read_into(blob, size_t(want) + 1);
    if (int64_t(blob.size()) > want) throw wrong(fmt::format("more than {}", want));
    if (int64_t(blob.size()) < want) throw wrong(fmt::format("{}", blob.size()));
    return blob;
}

/// The k or lambda of a layer from an .npy file: [out_c] int64 or int32; with bn_bits 32 every value fits
/// in int32.
std::vector<int64_t> read_constants(const std::string& path, const net::Layer& l, const char* name) {
    const NpyArray a = read_npy(path, {l.out.c}, {NpyType::I64, NpyType::I32},
                                fmt::format("the {} of {}", name, layer_text(l)));
    std::vector<int64_t> v(size_t(l.out.c));
    for (size_t i = 0; i < v.size(); ++i) {
        v[i] = a.at(i);
        if (l.bn_bits == 32 &&
            (v[i] < std::numeric_limits<int32_t>::min() || v[i] > std::numeric_limits<int32_t>::max()))
            throw std::runtime_error(fmt::format(
                "{}: {}[{}] = {} does not fit in the int32 that bn_bits 32 gives it", path, name, i, v[i]));
    }
    return v;
}

std::vector<int8_t> read_int8(const std::string& path, const std::vector<int64_t>& shape,
                              const std::string& what) {
    const NpyArray a = read_npy(path, shape, {NpyType::I8}, what);
    return std::vector<int8_t>(reinterpret_cast<const int8_t*>(a.data.data()),
                               reinterpret_cast<const int8_t*>(a.data.data()) + a.data.size());
}

/// The weights' shape in an .npy: [Cout][Kh][Kw][Cin/groups] (conv), [Nout][Nin] (linear).
std::vector<int64_t> weight_shape(const net::Layer& l) {
    if (l.op == net::Op::Linear) return {l.out.c, l.in.elements()};
    return {l.out.c, l.win.kh, l.win.kw, l.in.c / l.groups};
}

class LayerParamsReader {
  public:
    explicit LayerParamsReader(const FileLayer& fl) : m_(fl.keys), l_(fl.layer) {}

    /// The layer's keys (shift, add, avg, which weight files): every layer's are read before any file.
    net::LayerParams read_keys() {
        net::LayerParams p;
        read_shift(p);
        if (l_.op == net::Op::Add) {
            if (!m_.has("add")) throw m_.missing("add", "an add's multipliers, add: {m1: 32, m2: 32}");
            const MapReader a = m_.map("add", {"m1", "m2"}, "add");
            for (const char* key : {"m1", "m2"})
                if (!a.has(key)) throw a.missing(key, "out = clip_u8((a*m1 + b*m2) >> shift)");
            p.add_m1 = int32_t(a.uint("m1", 0, 65535));
            p.add_m2 = int32_t(a.uint("m2", 0, 65535));
        }
        if (l_.op == net::Op::AvgPool && m_.has("avg")) {
            const MapReader a = m_.map("avg", {"mul", "add"}, "avg");
            constexpr int64_t lo = std::numeric_limits<int32_t>::min(),
                              hi = std::numeric_limits<int32_t>::max();
            if (a.has("mul")) p.avg_mul = int32_t(a.integer("mul", lo, hi));
            if (a.has("add")) p.avg_add = int32_t(a.integer("add", lo, hi));
        }
        if (l_.op == net::Op::Conv || l_.op == net::Op::Linear) check_weight_keys();
        return p;
    }

    /// The layer's parameter files into `p`.
    void read_files(net::LayerParams& p) {
        if (l_.op == net::Op::Conv || l_.op == net::Op::Linear) read_weights(p);
        // k and lambda outside the range the kernels and ref compute exactly, at the key that gave them.
        if (const std::string why = ref::requant_layer_problem(l_, p); !why.empty()) {
            const char* key = blob_ ? "weights" : "k";
            throw m_.error(key, fmt::format("{}: {}: {}; {}", relative_to(m_.file(), m_.string(key)),
                                            layer_text(l_), why, ref::kRequantRangeHint));
        }
    }

  private:
    void read_shift(net::LayerParams& p) {
        const bool raw_linear = l_.op == net::Op::Linear && l_.out_int32;
        if (raw_linear && m_.has("shift"))
            throw m_.error("shift",
                           "a raw linear (out_int32: true) has no shift: its outputs are the int32 sums");
        const bool needed = l_.op == net::Op::Add || l_.has_constants();
        if (!m_.has("shift")) {
            if (needed) throw m_.missing("shift", "the requantisation's right shift");
            return;
        }
        const int max = l_.bn_bits == 32 || l_.op == net::Op::Add || l_.op == net::Op::AvgPool ? 31 : 62;
        p.shift = int(m_.uint("shift", 0, uint64_t(max)));
    }

    /// Runs `read` on a file key's resolved path; its errors are located at the key.
    template <class F>
    auto from_file(std::string_view key, F read) {
        const std::string path = relative_to(m_.file(), m_.string(key));
        try {
            return read(path);
        } catch (const config::ConfigError&) {
            throw;
        } catch (const std::runtime_error& e) {
            throw m_.error(key, e.what());
        }
    }

    /// The weights' keys: which files the layer gives, checked before any is read.
    void check_weight_keys() {
        if (!m_.has("weights"))
            throw m_.missing("weights",
                             "a DORY blob (*.hex: int8 weights, then k and lambda) or an int8 .npy");
        const std::string text = m_.string("weights");
        const std::string ext = std::filesystem::path(text).extension().string();
        if (ext != ".hex" && ext != ".npy")
            throw m_.error("weights", fmt::format("\"{}\": expected a DORY blob (*.hex) or a .npy file",
                                                  config::printable(text)));
        blob_ = ext == ".hex";
        for (const char* key : {"k", "lambda"}) {
            if (!l_.has_constants()) {
                if (m_.has(key))
                    throw m_.error(key, fmt::format("a raw linear (out_int32: true) has no {}", key));
            } else if (blob_ && m_.has(key)) {
                throw m_.error(key,
                               "the DORY blob in weights holds k and lambda (k: and lambda: go with .npy "
                               "weights)");
            } else if (!blob_ && !m_.has(key)) {
                throw m_.missing(key,
                                 fmt::format("the {} of each output channel (.npy, int64 or int32)", key));
            }
        }
    }

    void read_weights(net::LayerParams& p) {
        if (blob_) {
            from_file("weights", [&](const std::string& path) {
                const std::string blob = read_blob(path, l_);
                const size_t nw = size_t(l_.weights_bytes());
                p.weights.assign(reinterpret_cast<const int8_t*>(blob.data()),
                                 reinterpret_cast<const int8_t*>(blob.data()) + nw);
                const int b = l_.bn_bits / 8;
                for (int c = 0; l_.has_constants() && c < l_.out.c; ++c) {
                    p.k.push_back(le_int(&blob[nw + size_t(c) * size_t(b)], b));
                    p.lambda.push_back(le_int(&blob[nw + size_t(l_.out.c + c) * size_t(b)], b));
                }
                return 0;
            });
        } else {
            p.weights = from_file("weights", [&](const std::string& path) {
                return read_int8(path, weight_shape(l_), fmt::format("the weights of {}", layer_text(l_)));
            });
            for (const char* key : {"k", "lambda"})
                if (l_.has_constants())
                    (std::string_view(key) == "k" ? p.k : p.lambda) = from_file(
                        key, [&](const std::string& path) { return read_constants(path, l_, key); });
        }
        if (m_.has("bias"))
            p.bias = from_file("bias", [&](const std::string& path) {
                return read_int8(path, {l_.out.c}, fmt::format("the bias of {}", layer_text(l_)));
            });
    }

    bool blob_ = false;
    const MapReader& m_;
    const net::Layer& l_;
};

/// The synthetic image tiled to `shape` (channel c offset by 64*c), for a network that does not take
/// 200x200x1.
ref::Tensor calibration_input(const net::Shape& shape) {
    const ref::Tensor img = ref::synthetic_image();
    if (img.shape == shape) return img;
    ref::Tensor t(shape);
    for (int y = 0; y < shape.h; ++y)
        for (int x = 0; x < shape.w; ++x)
            for (int c = 0; c < shape.c; ++c)
                t.at(y, x, c) = uint8_t(img.at(y % img.shape.h, x % img.shape.w, 0) + 64 * c);
    return t;
}

} // namespace

net::NetParams synthetic_file_params(const net::Network& net, uint64_t seed, const MapReader& keys) {
    try {
        if (net.input == net::Shape{200, 200, 1}) return weights::synthetic_params(net, seed);
        return weights::synthetic_params(net, seed, calibration_input(net.input));
    } catch (const std::exception& e) {
        throw keys.error("synthetic", fmt::format("the synthetic parameters: {}", e.what()));
    }
}

net::NetParams per_layer_params(const std::string& file, const std::vector<FileLayer>& layers) {
    net::NetParams params;
    params.source = file;
    std::vector<LayerParamsReader> readers;
    for (const FileLayer& fl : layers) {
        readers.emplace_back(fl);
        params.layers.push_back(readers.back().read_keys());
    }
    for (size_t i = 0; i < readers.size(); ++i)
        readers[i].read_files(params.layers[i]);
    return params;
}

} // namespace gap8::netfile
