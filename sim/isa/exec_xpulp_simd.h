#pragma once
// Xpulpv2 packed SIMD on 2 halfwords (W = 16) or 4 bytes (W = 8) (xpulpv2.md B4; lane results as
// GVSoC's isa_lib/int.h computes them). One semantic function per (operation, width, operand
// source): the .sc form replicates rs2's low element and the .sci form the immediate into every
// lane, so that every form is the vector form on a second operand.
#include "sim/isa/exec_common.h"

namespace gap8::exec::simd {

enum class Src : uint8_t {
    Vec,    ///< .h / .b: rs2's lanes
    Scalar, ///< .sc: rs2's lane 0 in every lane
    Imm,    ///< .sci: the immediate in every lane
};

template <int W>
inline constexpr uint32_t kLaneMask = (1u << W) - 1;
template <int W>
inline constexpr int kLanes = 32 / W;

template <int W>
inline uint32_t lane(uint32_t v, int i) {
    return (v >> (i * W)) & kLaneMask<W>;
}
template <int W>
inline int32_t slane(uint32_t v, int i) {
    return int32_t(lane<W>(v, i) << (32 - W)) >> (32 - W);
}
template <int W>
inline uint32_t replicate(uint32_t v) {
    return (v & kLaneMask<W>)*(W == 8 ? 0x01010101u : 0x00010001u);
}

template <int W, Src S>
inline uint32_t operand_b(const Hart& h, const Decoded& d) {
    if constexpr (S == Src::Vec) return h.x[d.rs2];
    if constexpr (S == Src::Scalar) return replicate<W>(h.x[d.rs2]);
    return replicate<W>(uint32_t(d.imm));
}

// Lane operations on raw lane bits (the result is cut to the lane width).
struct Add {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return a + b;
    }
};
struct Sub {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return a - b;
    }
};
// The lane sum wraps to W bits before the arithmetic shift (GVSoC VEC_EXPR AVG).
struct Avg {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return uint32_t(slane<W>(a + b, 0) >> 1);
    }
};
struct Min {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return slane<W>(a, 0) < slane<W>(b, 0) ? a : b;
    }
};
struct Minu {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return a < b ? a : b;
    }
};
struct Max {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return slane<W>(a, 0) > slane<W>(b, 0) ? a : b;
    }
};
struct Maxu {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return a > b ? a : b;
    }
};
// Shifts use the low log2(W) bits of the amount.
struct Srl {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return a >> (b & (W - 1));
    }
};
struct Sra {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return uint32_t(slane<W>(a, 0) >> (b & (W - 1)));
    }
};
struct Sll {
    template <int W>
    static uint32_t op(uint32_t a, uint32_t b) {
        return a << (b & (W - 1));
    }
};

template <class Op, int W, Src S>
inline uint32_t lanewise(Hart& h, const Decoded& d, uint32_t pc) {
    uint32_t a = h.x[d.rs1], b = operand_b<W, S>(h, d), out = 0;
    for (int i = 0; i < kLanes<W>; ++i)
        out |= (Op::template op<W>(lane<W>(a, i), lane<W>(b, i)) & kLaneMask<W>) << (i * W);
    h.x[d.rd] = out;
    return next(d, pc);
}

template <int W>
inline uint32_t abs(Hart& h, const Decoded& d, uint32_t pc) {
    uint32_t a = h.x[d.rs1], out = 0;
    for (int i = 0; i < kLanes<W>; ++i) {
        int32_t v = slane<W>(a, i);
        out |= (uint32_t(v < 0 ? -v : v) & kLaneMask<W>) << (i * W); // abs(-128) stays 0x80
    }
    h.x[d.rd] = out;
    return next(d, pc);
}

// Element index: the immediate's low bits (imm mod the lane count).
template <int W>
inline int index_of(const Decoded& d) {
    return d.imm & (kLanes<W> - 1);
}

template <int W>
inline uint32_t extract(Hart& h, const Decoded& d, uint32_t pc) {
    h.x[d.rd] = uint32_t(slane<W>(h.x[d.rs1], index_of<W>(d)));
    return next(d, pc);
}
template <int W>
inline uint32_t extractu(Hart& h, const Decoded& d, uint32_t pc) {
    h.x[d.rd] = lane<W>(h.x[d.rs1], index_of<W>(d));
    return next(d, pc);
}
template <int W>
inline uint32_t insert(Hart& h, const Decoded& d, uint32_t pc) {
    int shift = index_of<W>(d) * W;
    h.x[d.rd] = (h.x[d.rd] & ~(kLaneMask<W> << shift)) | ((h.x[d.rs1] & kLaneMask<W>) << shift);
    return next(d, pc);
}

// Dot products: the sum of the lane products, wrapped to 32 bits; rs1 lanes signed or not
// (kSignedA), rs2 lanes likewise (kSignedB). sdot* add it to rd.
template <bool kSignedA, bool kSignedB, int W, Src S, bool kAccumulate>
inline uint32_t dot(Hart& h, const Decoded& d, uint32_t pc) {
    uint32_t a = h.x[d.rs1], b = operand_b<W, S>(h, d);
    uint32_t sum = kAccumulate ? h.x[d.rd] : 0;
    for (int i = 0; i < kLanes<W>; ++i) {
        int64_t x = kSignedA ? slane<W>(a, i) : int64_t(lane<W>(a, i));
        int64_t y = kSignedB ? slane<W>(b, i) : int64_t(lane<W>(b, i));
        sum += uint32_t(x * y);
    }
    h.x[d.rd] = sum;
    return next(d, pc);
}

// shuffle2: each result lane picks lane (sel mod lanes) of rs1 if sel's next bit (the value
// kLanes) is set, else of rd; sel is the same lane of rs2.
template <int W>
inline uint32_t shuffle2(Hart& h, const Decoded& d, uint32_t pc) {
    uint32_t a = h.x[d.rs1], sel = h.x[d.rs2], old = h.x[d.rd], out = 0;
    for (int i = 0; i < kLanes<W>; ++i) {
        uint32_t s_i = lane<W>(sel, i);
        uint32_t src = (s_i & kLanes<W>) ? a : old;
        out |= lane<W>(src, int(s_i & (kLanes<W> - 1))) << (i * W);
    }
    h.x[d.rd] = out;
    return next(d, pc);
}

// Packing: pv.pack.h = {rs1.h0, rs2.h0}; packhi.b / packlo.b write rs1.b0, rs2.b0 into rd's upper
// or lower half; Xgap8's pv.pack.h.h = {rs1.h1, rs2.h1}, pv.pack.h.l = {rs1.h0, rs2.h0}.
GAP8_EXEC(pack_h) {
    h.x[d.rd] = (h.x[d.rs1] << 16) | (h.x[d.rs2] & 0xFFFF);
    return next(d, pc);
}
GAP8_EXEC(packhi_b) {
    h.x[d.rd] = (h.x[d.rs1] & 0xFF) << 24 | (h.x[d.rs2] & 0xFF) << 16 | (h.x[d.rd] & 0xFFFF);
    return next(d, pc);
}
GAP8_EXEC(packlo_b) {
    h.x[d.rd] = (h.x[d.rd] & 0xFFFF0000) | (h.x[d.rs1] & 0xFF) << 8 | (h.x[d.rs2] & 0xFF);
    return next(d, pc);
}
GAP8_EXEC(pack_h_h) {
    h.x[d.rd] = (h.x[d.rs1] & 0xFFFF0000) | (h.x[d.rs2] >> 16);
    return next(d, pc);
}

} // namespace gap8::exec::simd
