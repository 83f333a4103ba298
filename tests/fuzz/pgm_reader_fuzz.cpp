// libFuzzer target: the PGM reader must turn any bytes into an image whose size is its header's, or a
// std::runtime_error; never a crash, a sanitizer report or an allocation the header alone asks for. The
// file reader (bounded reads) must agree with the reader on bytes, and the network-input rules (200x200,
// the bottom-centre crop) must hold for every image read.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include <unistd.h>

#include "kernels/ref/image.h"
#include "kernels/ref/pgm.h"

namespace {

/// The outcome of a read: the image, or the error message.
struct Outcome {
    bool ok = false;
    gap8::ref::Tensor image;
    std::string error;
};

template <class F>
Outcome attempt(F&& read) {
    Outcome o;
    try {
        o.image = read();
        o.ok = true;
    } catch (const std::runtime_error& e) {
        o.error = e.what();
    }
    return o;
}

const std::string& temp_path() {
    static const std::string path = "/tmp/gap8sim_pgm_fuzz_" + std::to_string(getpid()) + ".pgm";
    return path;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace gap8::ref;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const std::string name = temp_path();
    const Outcome from_bytes = attempt([&] { return parse_pgm(bytes, name); });
    if (from_bytes.ok) {
        const PgmHeader h = parse_pgm_header(bytes, name);
        const Tensor& t = from_bytes.image;
        // The image has exactly the header's width*height pixels, and they are the bytes after the header.
        if (h.width < 1 || h.height < 1 || h.width > kMaxPgmSide || h.height > kMaxPgmSide) std::abort();
        if (!(t.shape == gap8::net::Shape{h.height, h.width, 1})) std::abort();
        if (t.data.size() != size_t(h.width) * size_t(h.height)) std::abort();
        if (h.pixel_offset + t.data.size() > size) std::abort();
        if (std::memcmp(t.data.data(), data + h.pixel_offset, t.data.size()) != 0) std::abort();
        // The network's input: 200x200 as is, anything else an error without --crop, the crop's corners.
        const Outcome input = attempt([&] { return network_input(t, name, false); });
        if (input.ok != (h.width == 200 && h.height == 200)) std::abort();
        const int side = std::min(h.width, h.height);
        const Tensor c = crop_bottom_centre(t, side);
        if (!(c.shape == gap8::net::Shape{side, side, 1})) std::abort();
        if (c.at(side - 1, 0, 0) != t.at(h.height - 1, (h.width - side) / 2, 0)) std::abort();
    } else if (from_bytes.error.rfind(name + ": ", 0) != 0) {
        std::abort(); // every message starts with the file's name
    }
    // The file reader reads the same bytes in bounded pieces: the same image or the same message.
    if (FILE* f = std::fopen(name.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
        const Outcome from_file = attempt([&] { return read_pgm(name); });
        std::remove(name.c_str());
        if (from_file.ok != from_bytes.ok || from_file.error != from_bytes.error) std::abort();
        if (from_file.ok && from_file.image.data != from_bytes.image.data) std::abort();
    }
    return 0;
}
