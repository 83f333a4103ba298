#include "kernels/net/layer.h"

namespace gap8::net {

const char* op_name(Op op) {
    switch (op) {
    case Op::Conv: return "conv";
    case Op::MaxPool: return "maxpool";
    case Op::Add: return "add";
    case Op::Linear: return "linear";
    }
    return "?";
}

int64_t Layer::macs() const {
    switch (op) {
    case Op::Conv: return out.elements() * kernel * kernel * (in.c / groups);
    case Op::Linear: return in.elements() * out.c;
    default: return 0;
    }
}

int64_t Layer::weights_bytes() const {
    switch (op) {
    case Op::Conv: return int64_t(out.c) * kernel * kernel * (in.c / groups);
    case Op::Linear: return in.elements() * out.c;
    default: return 0;
    }
}

int64_t Layer::constants_bytes() const { return op == Op::Conv ? int64_t(out.c) * 16 : 0; }

int64_t Layer::in_bytes() const { return in.elements(); }

int64_t Layer::out_bytes() const { return op == Op::Linear ? int64_t(out.c) * 4 : out.elements(); }

} // namespace gap8::net
