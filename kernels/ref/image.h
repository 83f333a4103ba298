#pragma once
// The network's input: a 200x200 8-bit grayscale image, from a PGM file or synthesised.
#include <string>

#include "kernels/ref/pgm.h"
#include "kernels/ref/tensor.h"

namespace gap8::ref {

/// The deployed app's crop (workload.md section 0): the bottom-centre 200x200 window, i.e. rows H-200..H-1
/// and columns (W-200)/2 .. +199; for the 324x244 Himax frame rows 44-243, columns 62-261.
Tensor crop_bottom_centre(const Tensor& image, int size = 200);

/// The network's input from an image read from `name`: 200x200 is used as is; any other size is an error
/// naming `name` unless `crop` is set, in which case crop_bottom_centre is applied (an image smaller than
/// 200x200 is always an error).
Tensor network_input(Tensor image, const std::string& name, bool crop);

/// network_input(read_pgm(path), path, crop).
Tensor load_input_image(const std::string& path, bool crop);

/// A deterministic 200x200 test image (a corridor-like pattern: a horizon, converging floor edges, texture
/// and pseudo-random noise), so that nothing depends on files outside the repository.
Tensor synthetic_image();

} // namespace gap8::ref
