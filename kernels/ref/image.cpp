#include "kernels/ref/image.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8::ref {

namespace {

/// The next whitespace-separated header token, skipping '#' comments.
std::string header_token(std::istream& in) {
    std::string tok;
    int ch;
    while ((ch = in.get()) != EOF) {
        if (ch == '#' && tok.empty()) {
            while ((ch = in.get()) != EOF && ch != '\n') {
            }
            continue;
        }
        if (std::isspace(ch)) {
            if (!tok.empty()) return tok;
            continue;
        }
        tok += char(ch);
        if (tok.size() > 12) break; // no header number is this long: a binary file
    }
    return tok;
}

int header_int(std::istream& in, const std::string& path, const char* what) {
    const std::string tok = header_token(in);
    try {
        size_t used = 0;
        int v = std::stoi(tok, &used);
        if (used == tok.size() && v > 0) return v;
    } catch (const std::exception&) {
    }
    throw std::runtime_error(fmt::format("{}: PGM header: bad {} '{}'", path, what, tok));
}

} // namespace

Tensor read_pgm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open");
    char magic[2] = {0, 0};
    in.read(magic, 2);
    if (in.gcount() != 2 || magic[0] != 'P' || magic[1] != '5')
        throw std::runtime_error(
            fmt::format("{}: not a binary PGM (first bytes 0x{:02x} 0x{:02x}, expected \"P5\")", path,
                        uint8_t(magic[0]), uint8_t(magic[1])));
    const int w = header_int(in, path, "width"), h = header_int(in, path, "height");
    const int maxval = header_int(in, path, "maxval");
    if (maxval > 255)
        throw std::runtime_error(fmt::format("{}: maxval {}: only 8-bit PGM is supported", path, maxval));
    // header_token consumed exactly one whitespace byte after maxval, as the format requires.
    if (int64_t(w) * h > 16384LL * 16384)
        throw std::runtime_error(
            fmt::format("{}: {}x{} is implausibly large for a camera frame", path, w, h));
    Tensor t({h, w, 1});
    in.read(reinterpret_cast<char*>(t.data.data()), std::streamsize(t.data.size()));
    if (size_t(in.gcount()) != t.data.size())
        throw std::runtime_error(fmt::format("{}: truncated: {} pixel bytes, {}x{} = {} expected", path,
                                             in.gcount(), w, h, t.data.size()));
    return t;
}

Tensor crop_bottom_centre(const Tensor& image, int size) {
    const net::Shape s = image.shape;
    if (s.h < size || s.w < size)
        throw std::runtime_error(
            fmt::format("image {}x{} is smaller than the {}x{} crop", s.w, s.h, size, size));
    const int y0 = s.h - size, x0 = (s.w - size) / 2;
    Tensor out({size, size, s.c});
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            for (int c = 0; c < s.c; ++c)
                out.at(y, x, c) = image.at(y0 + y, x0 + x, c);
    return out;
}

Tensor load_input_image(const std::string& path, bool crop) {
    Tensor t = read_pgm(path);
    if (t.shape.h == 200 && t.shape.w == 200) return t;
    if (!crop)
        throw std::runtime_error(
            fmt::format("{}: image is {}x{}, the network takes 200x200 (use --crop for the "
                        "deployed app's bottom-centre crop, e.g. of a 324x244 frame)",
                        path, t.shape.w, t.shape.h));
    try {
        return crop_bottom_centre(t);
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

Tensor synthetic_image() {
    Tensor t({200, 200, 1});
    uint32_t state = 0x2545F491u; // xorshift32: the same bytes on every platform
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x) {
            state ^= state << 13, state ^= state >> 17, state ^= state << 5;
            double v;
            const double dx = std::abs(x - 100.0), edge = (y - 80.0) * 0.9; // floor edges meet at the horizon
            if (y < 80)
                v = 150 + 40 * std::sin(x * 0.21) * std::cos(y * 0.13); // far wall, textured
            else if (dx < edge)
                v = 90 + 0.5 * (y - 80) + 25 * std::sin((x - 100.0) / (y - 79.0) * 9.0); // floor tiles
            else
                v = 200 - 0.6 * (y - 80) + 20 * std::sin(y * 0.35); // side walls
            v += double(state % 33) - 16.0;
            t.at(y, x, 0) = uint8_t(std::clamp(std::lround(v), 0l, 255l));
        }
    return t;
}

} // namespace gap8::ref
