#pragma once
// A uint8 activation tensor in HWC order (channel fastest), as the deployed code stores it in L2.
#include <cstdint>
#include <vector>

#include "kernels/net/layer.h"

namespace gap8::ref {

struct Tensor {
    net::Shape shape;
    std::vector<uint8_t> data; ///< shape.elements() bytes, index (y * W + x) * C + c

    Tensor() = default;
    explicit Tensor(net::Shape s) : shape(s), data(size_t(s.elements())) {}
    uint8_t at(int y, int x, int c) const { return data[(size_t(y) * shape.w + x) * shape.c + c]; }
    uint8_t& at(int y, int x, int c) { return data[(size_t(y) * shape.w + x) * shape.c + c]; }
};

} // namespace gap8::ref
