#include "kernels/ref/image.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8::ref {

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

Tensor network_input(Tensor image, const std::string& name, bool crop) {
    if (image.shape.h == 200 && image.shape.w == 200) return image;
    if (!crop)
        throw std::runtime_error(
            fmt::format("{}: image is {}x{}, the network takes 200x200 (use --crop for the "
                        "deployed app's bottom-centre crop, e.g. of a 324x244 frame)",
                        name, image.shape.w, image.shape.h));
    try {
        return crop_bottom_centre(image);
    } catch (const std::exception& e) {
        throw std::runtime_error(name + ": " + e.what());
    }
}

Tensor load_input_image(const std::string& path, bool crop) {
    return network_input(read_pgm(path), path, crop);
}

namespace {

Tensor make_synthetic_image() {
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

} // namespace

Tensor synthetic_image() {
    // Drawn once per process (its sines cost ~9 M host instructions); it has no inputs.
    static const Tensor image = make_synthetic_image();
    return image;
}

} // namespace gap8::ref
