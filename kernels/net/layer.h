#pragma once
// One layer of a CNN as the deployed code sees it: operator, HWC shapes, kernel geometry and which
// earlier layers it reads. Derived sizes (MACs, bytes) are computed here, in one place.
#include <cstdint>
#include <string>

namespace gap8::net {

/// An activation tensor's shape, HWC (channel fastest), one byte per element (uint8).
struct Shape {
    int h = 0, w = 0, c = 0;
    int64_t elements() const { return int64_t(h) * w * c; }
    bool operator==(const Shape&) const = default;
};

enum class Op {
    Conv,    ///< convolution (groups = 1 standard, groups = C depthwise) + BN/ReLU6 requant to uint8
    MaxPool, ///< k x k max-pool, stride s
    Add,     ///< element-wise add of two uint8 tensors with requant
    Linear,  ///< fully connected, raw int32 outputs (pulp_nn_linear_out_32)
};

const char* op_name(Op op);

/// Index of the producing layer; kNetworkInput for the image.
inline constexpr int kNetworkInput = -1;

struct Layer {
    std::string name;      ///< "B1.conv1"
    std::string dory_name; ///< DORY's generated name, e.g. "ConvBNRelu2" (also the blob file stem)
    Op op = Op::Conv;
    Shape in, out;
    int kernel = 1, stride = 1, pad = 0, groups = 1;
    int input = kNetworkInput;  ///< layer whose output this one reads
    int input2 = kNetworkInput; ///< second operand of an Add (the by-pass branch), else unused

    bool depthwise() const { return op == Op::Conv && groups > 1; }
    /// Multiply-accumulates of one inference (conv and linear; 0 for pool and add).
    int64_t macs() const;
    /// int8 weight bytes: Cout * Kh * Kw * Cin / groups (Linear: Nout * Nin).
    int64_t weights_bytes() const;
    /// Requantisation constants in bytes: int64 k and lambda per output channel (16 B/channel) for a
    /// Conv, 0 otherwise (the Add's m1, m2, shift and the per-layer shifts are immediates in the code).
    int64_t constants_bytes() const;
    int64_t in_bytes() const;  ///< one input operand
    int64_t out_bytes() const; ///< uint8 output, or 4 B per int32 output of a Linear
};

} // namespace gap8::net
