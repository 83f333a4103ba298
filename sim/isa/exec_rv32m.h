#pragma once
// RV32M semantics, with the spec's results for division by zero and overflow.
#include <limits>

#include "sim/isa/exec_common.h"

namespace gap8::exec {

GAP8_EXEC(mul) {
    h.x[d.rd] = h.x[d.rs1] * h.x[d.rs2];
    return next(d, pc);
}
GAP8_EXEC(mulh) {
    h.x[d.rd] = uint32_t((int64_t(s(h.x[d.rs1])) * int64_t(s(h.x[d.rs2]))) >> 32);
    return next(d, pc);
}
GAP8_EXEC(mulhsu) {
    h.x[d.rd] = uint32_t((int64_t(s(h.x[d.rs1])) * int64_t(uint64_t(h.x[d.rs2]))) >> 32);
    return next(d, pc);
}
GAP8_EXEC(mulhu) {
    h.x[d.rd] = uint32_t((uint64_t(h.x[d.rs1]) * uint64_t(h.x[d.rs2])) >> 32);
    return next(d, pc);
}

GAP8_EXEC(div) {
    int32_t a = s(h.x[d.rs1]), b = s(h.x[d.rs2]);
    if (b == 0)
        h.x[d.rd] = 0xFFFFFFFFu;
    else if (a == std::numeric_limits<int32_t>::min() && b == -1)
        h.x[d.rd] = uint32_t(a);
    else
        h.x[d.rd] = uint32_t(a / b);
    return next(d, pc);
}
GAP8_EXEC(divu) {
    uint32_t a = h.x[d.rs1], b = h.x[d.rs2];
    h.x[d.rd] = b == 0 ? 0xFFFFFFFFu : a / b;
    return next(d, pc);
}
GAP8_EXEC(rem) {
    int32_t a = s(h.x[d.rs1]), b = s(h.x[d.rs2]);
    if (b == 0)
        h.x[d.rd] = uint32_t(a);
    else if (a == std::numeric_limits<int32_t>::min() && b == -1)
        h.x[d.rd] = 0;
    else
        h.x[d.rd] = uint32_t(a % b);
    return next(d, pc);
}
GAP8_EXEC(remu) {
    uint32_t a = h.x[d.rs1], b = h.x[d.rs2];
    h.x[d.rd] = b == 0 ? a : a % b;
    return next(d, pc);
}

} // namespace gap8::exec
