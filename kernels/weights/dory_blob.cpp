#include "kernels/weights/dory_blob.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "kernels/ref/input_file.h"
#include "kernels/ref/requant_range.h"

namespace gap8::weights {

namespace {

/// out_shift_vector of the generated network.c, DORY layer order (workload.md A.3); pool and FC have none.
struct DoryShifts {
    const char* network_id;
    int shifts[15];
};
constexpr DoryShifts kShifts[] = {
    {"resblock-g1.0-bypass", {22, 0, 21, 23, 23, 6, 23, 23, 22, 6, 23, 23, 23, 6, 0}},
    {"depthwise-g0.125-nobypass", {23, 0, 20, 21, 21, 22, 22, 21, 21, 22, 22, 22, 21, 23, 0}},
};
constexpr int32_t kAddMultiplier = 32; // m1 = m2 = 32 in every add of PULP-Dronet v3

int64_t le_int64(const char* p) {
    uint64_t v = 0;
    for (int i = 7; i >= 0; --i)
        v = (v << 8) | uint8_t(p[i]);
    return int64_t(v);
}

/// What a blob of `l` holds, for the messages.
std::string blob_contents(const net::Layer& l, int64_t want) {
    return fmt::format("layer {} ({}) needs {} ({} int8 weights + {} bytes of int64 k and lambda)", l.name,
                       l.dory_name, want, l.weights_bytes(), l.constants_bytes());
}

/// The `want` bytes of a blob file. A missing or unreadable file, a directory, a file of another size (a
/// regular file's size is checked before reading; a pipe is read up to one byte more) throw
/// std::runtime_error naming the file, the layer and both sizes.
std::string read_blob(const std::string& path, const net::Layer& l, int64_t want) {
    std::string blob;
    int64_t file_bytes = -1;
    try {
        ref::InputFile file(path, "a DORY weight blob");
        file_bytes = file.size_bytes();
        if (file_bytes < 0 || file_bytes == want) file.read_into(blob, size_t(want) + 1);
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(
            fmt::format("{} (the blob of layer {} ({}), {} bytes)", e.what(), l.name, l.dory_name, want));
    }
    if (file_bytes >= 0 && file_bytes != want)
        throw std::runtime_error(
            fmt::format("{}: {} bytes, but {}", path, file_bytes, blob_contents(l, want)));
    if (int64_t(blob.size()) < want)
        throw std::runtime_error(
            fmt::format("{}: {} bytes, but {}", path, blob.size(), blob_contents(l, want)));
    if (int64_t(blob.size()) > want)
        throw std::runtime_error(
            fmt::format("{}: more than {} bytes, but {}", path, want, blob_contents(l, want)));
    return blob;
}

} // namespace

int64_t dory_blob_bytes(const net::Layer& l) { return l.weights_bytes() + l.constants_bytes(); }

net::NetParams load_dory_params(const net::Network& net, const std::string& dir) {
    const DoryShifts* shifts = nullptr;
    for (const DoryShifts& s : kShifts)
        if (net.id == s.network_id) shifts = &s;
    if (!shifts)
        throw std::runtime_error(fmt::format("{}: no DORY per-layer shifts are known for network {} (known: "
                                             "resblock-g1.0-bypass, depthwise-g0.125-nobypass)",
                                             dir, net.id));
    if (net.layers.size() != std::size(shifts->shifts))
        throw std::logic_error(net.id + ": layer count differs from the DORY shift table");
    net::NetParams params;
    params.source = dir;
    for (size_t i = 0; i < net.layers.size(); ++i) {
        const net::Layer& l = net.layers[i];
        net::LayerParams p;
        p.shift = shifts->shifts[i];
        if (l.op == net::Op::Add) p.add_m1 = p.add_m2 = kAddMultiplier;
        const int64_t want = dory_blob_bytes(l);
        if (want > 0) {
            const std::string path = (std::filesystem::path(dir) / (l.dory_name + "_weights.hex")).string();
            const std::string blob = read_blob(path, l, want);
            const size_t nw = size_t(l.weights_bytes());
            p.weights.assign(reinterpret_cast<const int8_t*>(blob.data()),
                             reinterpret_cast<const int8_t*>(blob.data()) + nw);
            for (int c = 0; l.op == net::Op::Conv && c < l.out.c; ++c) {
                p.k.push_back(le_int64(&blob[nw + size_t(c) * 8]));
                p.lambda.push_back(le_int64(&blob[nw + size_t(l.out.c + c) * 8]));
            }
            if (const std::string why = ref::requant_layer_problem(l, p); !why.empty())
                throw std::runtime_error(fmt::format("{}: layer {} ({}): {}; {}", path, l.name, l.dory_name,
                                                     why, ref::kRequantRangeHint));
        }
        params.layers.push_back(std::move(p));
    }
    return params;
}

} // namespace gap8::weights
