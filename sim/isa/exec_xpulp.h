#pragma once
// Xpulpv2 scalar semantics (xpulpv2.md B4; results as GVSoC's pulp_v2.hpp and isa_lib/int.h
// compute them): post-increment and register-offset loads and stores, p.elw, MAC, clip, min/max,
// bit counting and bit fields, add/multiply with normalisation, and the immediate branches.
#include <algorithm>
#include <bit>

#include "sim/isa/exec_common.h"
#include "sim/isa/exec_rv32i.h"

namespace gap8::exec {

// ---- loads and stores ----
// Post-increment: the access uses the old rs1, then rs1 advances. When rd == rs1 the loaded value
// wins (RI5CY writes the load result back after the EX-stage address update). A faulting access
// changes no register.

template <typename T, typename Ext>
inline uint32_t load_as(Hart& h, uint32_t addr) {
    return uint32_t(Ext(h.bus->load<T>(addr)));
}

template <typename T, typename Ext>
inline uint32_t load_postinc_imm(Hart& h, const Decoded& d, uint32_t pc) {
    uint32_t base = h.x[d.rs1];
    uint32_t v = load_as<T, Ext>(h, base);
    h.x[d.rs1] = base + d.imm;
    h.x[d.rd] = v;
    return next(d, pc);
}
template <typename T, typename Ext>
inline uint32_t load_postinc_reg(Hart& h, const Decoded& d, uint32_t pc) {
    uint32_t base = h.x[d.rs1], step = h.x[d.rs2];
    uint32_t v = load_as<T, Ext>(h, base);
    h.x[d.rs1] = base + step;
    h.x[d.rd] = v;
    return next(d, pc);
}
template <typename T, typename Ext>
inline uint32_t load_reg(Hart& h, const Decoded& d, uint32_t pc) {
    h.x[d.rd] = load_as<T, Ext>(h, h.x[d.rs1] + h.x[d.rs2]);
    return next(d, pc);
}

template <typename T>
inline uint32_t store_postinc_imm(Hart& h, const Decoded& d, uint32_t pc) {
    uint32_t base = h.x[d.rs1];
    h.bus->store<T>(base, T(h.x[d.rs2]));
    h.x[d.rs1] = base + d.imm;
    return next(d, pc);
}
// Register forms: rs3 (bits 11:7) is in d.imm.
template <typename T>
inline uint32_t store_postinc_reg(Hart& h, const Decoded& d, uint32_t pc) {
    uint32_t base = h.x[d.rs1], step = h.x[d.imm];
    h.bus->store<T>(base, T(h.x[d.rs2]));
    h.x[d.rs1] = base + step;
    return next(d, pc);
}
template <typename T>
inline uint32_t store_reg(Hart& h, const Decoded& d, uint32_t pc) {
    h.bus->store<T>(h.x[d.rs1] + h.x[d.imm], T(h.x[d.rs2]));
    return next(d, pc);
}

// p.elw: a plain 32-bit load; the event unit behind the address does the waiting.
GAP8_EXEC(p_elw) {
    h.x[d.rd] = h.bus->load<uint32_t>(h.x[d.rs1] + d.imm);
    return next(d, pc);
}

// ---- multiply-accumulate ----
inline int32_t lo16(uint32_t v) { return int16_t(v & 0xFFFF); }

GAP8_EXEC(p_mac) {
    h.x[d.rd] += h.x[d.rs1] * h.x[d.rs2];
    return next(d, pc);
}
GAP8_EXEC(p_msu) {
    h.x[d.rd] -= h.x[d.rs1] * h.x[d.rs2];
    return next(d, pc);
}
// N forms: an arithmetic shift right by Is3 of the 32-bit (wrapped) result.
GAP8_EXEC(p_addN) {
    h.x[d.rd] = uint32_t(s(h.x[d.rs1] + h.x[d.rs2]) >> d.imm);
    return next(d, pc);
}
GAP8_EXEC(p_mulsN) {
    h.x[d.rd] = uint32_t(s(uint32_t(lo16(h.x[d.rs1]) * lo16(h.x[d.rs2]))) >> d.imm);
    return next(d, pc);
}
GAP8_EXEC(p_macsN) {
    h.x[d.rd] = uint32_t(s(h.x[d.rd] + uint32_t(lo16(h.x[d.rs1]) * lo16(h.x[d.rs2]))) >> d.imm);
    return next(d, pc);
}

// ---- clip, abs, min/max, extension ----
// Immediate bound Is2: [-2^(Is2-1), 2^(Is2-1) - 1]; Is2 = 0 behaves as Is2 = 1 (GVSoC p_clipi_exec).
inline int32_t clip_bound(int32_t is2) { return int32_t((1u << std::max(is2 - 1, 0)) - 1); }
inline uint32_t clip(int32_t a, int32_t low, int32_t high) {
    return uint32_t(a < low ? low : a > high ? high : a);
}
inline uint32_t clipu(int32_t a, int32_t high) { return uint32_t(a > high ? high : a <= 0 ? 0 : a); }

GAP8_EXEC(p_clip) {
    int32_t high = clip_bound(d.imm);
    h.x[d.rd] = clip(s(h.x[d.rs1]), -high - 1, high);
    return next(d, pc);
}
GAP8_EXEC(p_clipu) {
    h.x[d.rd] = clipu(s(h.x[d.rs1]), clip_bound(d.imm));
    return next(d, pc);
}
// Register bound: [-(rs2 + 1), rs2] (low = ~rs2) and [0, rs2].
GAP8_EXEC(p_clipr) {
    h.x[d.rd] = clip(s(h.x[d.rs1]), s(~h.x[d.rs2]), s(h.x[d.rs2]));
    return next(d, pc);
}
GAP8_EXEC(p_clipur) {
    h.x[d.rd] = clipu(s(h.x[d.rs1]), s(h.x[d.rs2]));
    return next(d, pc);
}
GAP8_EXEC(p_abs) {
    uint32_t a = h.x[d.rs1];
    h.x[d.rd] = s(a) < 0 ? 0u - a : a;
    return next(d, pc);
}
GAP8_EXEC(p_min) {
    h.x[d.rd] = uint32_t(std::min(s(h.x[d.rs1]), s(h.x[d.rs2])));
    return next(d, pc);
}
GAP8_EXEC(p_minu) {
    h.x[d.rd] = std::min(h.x[d.rs1], h.x[d.rs2]);
    return next(d, pc);
}
GAP8_EXEC(p_max) {
    h.x[d.rd] = uint32_t(std::max(s(h.x[d.rs1]), s(h.x[d.rs2])));
    return next(d, pc);
}
GAP8_EXEC(p_maxu) {
    h.x[d.rd] = std::max(h.x[d.rs1], h.x[d.rs2]);
    return next(d, pc);
}
GAP8_EXEC(p_exths) {
    h.x[d.rd] = uint32_t(int16_t(h.x[d.rs1]));
    return next(d, pc);
}
GAP8_EXEC(p_exthz) {
    h.x[d.rd] = uint16_t(h.x[d.rs1]);
    return next(d, pc);
}
GAP8_EXEC(p_extbs) {
    h.x[d.rd] = uint32_t(int8_t(h.x[d.rs1]));
    return next(d, pc);
}
GAP8_EXEC(p_extbz) {
    h.x[d.rd] = uint8_t(h.x[d.rs1]);
    return next(d, pc);
}

// ---- bit counting ----
// ff1 / fl1 of 0 give 32; clb counts the leading bits equal to the sign bit, minus one (0 for 0).
GAP8_EXEC(p_ff1) {
    h.x[d.rd] = uint32_t(std::countr_zero(h.x[d.rs1]));
    return next(d, pc);
}
GAP8_EXEC(p_fl1) {
    uint32_t a = h.x[d.rs1];
    h.x[d.rd] = a ? uint32_t(31 - std::countl_zero(a)) : 32;
    return next(d, pc);
}
GAP8_EXEC(p_clb) {
    uint32_t a = h.x[d.rs1];
    h.x[d.rd] = a ? uint32_t(std::countl_zero(a ^ uint32_t(s(a) >> 31)) - 1) : 0;
    return next(d, pc);
}
GAP8_EXEC(p_cnt) {
    h.x[d.rd] = uint32_t(std::popcount(h.x[d.rs1]));
    return next(d, pc);
}

// ---- bit fields ----
// A field control word holds size - 1 in bits [9:5] and the offset in bits [4:0]: the immediate
// forms' bits[29:20] and the register forms' rs2 alike.
struct BitField {
    uint32_t offset, width, mask; ///< mask: the field's bits in place (cut off at bit 31)
    explicit BitField(uint32_t control)
        : offset(control & 31), width(std::min((control >> 5 & 31) + 1, 32 - (control & 31))),
          mask(uint32_t(((uint64_t{1} << width) - 1) << offset)) {}
    uint32_t extract(uint32_t v) const { return (v & mask) >> offset; }
    int32_t extract_signed(uint32_t v) const {
        return int32_t(extract(v) << (32 - width)) >> (32 - width); // sign bit of the field
    }
};

GAP8_EXEC(p_extract) {
    h.x[d.rd] = uint32_t(BitField(uint32_t(d.imm)).extract_signed(h.x[d.rs1]));
    return next(d, pc);
}
GAP8_EXEC(p_extractu) {
    h.x[d.rd] = BitField(uint32_t(d.imm)).extract(h.x[d.rs1]);
    return next(d, pc);
}
GAP8_EXEC(p_insert) {
    BitField f(uint32_t(d.imm));
    h.x[d.rd] = (h.x[d.rd] & ~f.mask) | ((h.x[d.rs1] << f.offset) & f.mask);
    return next(d, pc);
}
GAP8_EXEC(p_bclr) {
    h.x[d.rd] = h.x[d.rs1] & ~BitField(uint32_t(d.imm)).mask;
    return next(d, pc);
}
GAP8_EXEC(p_bset) {
    h.x[d.rd] = h.x[d.rs1] | BitField(uint32_t(d.imm)).mask;
    return next(d, pc);
}
GAP8_EXEC(p_extractr) {
    h.x[d.rd] = uint32_t(BitField(h.x[d.rs2]).extract_signed(h.x[d.rs1]));
    return next(d, pc);
}
GAP8_EXEC(p_extractur) {
    h.x[d.rd] = BitField(h.x[d.rs2]).extract(h.x[d.rs1]);
    return next(d, pc);
}
GAP8_EXEC(p_insertr) {
    BitField f(h.x[d.rs2]);
    h.x[d.rd] = (h.x[d.rd] & ~f.mask) | ((h.x[d.rs1] << f.offset) & f.mask);
    return next(d, pc);
}
GAP8_EXEC(p_bclrr) {
    h.x[d.rd] = h.x[d.rs1] & ~BitField(h.x[d.rs2]).mask;
    return next(d, pc);
}
GAP8_EXEC(p_bsetr) {
    h.x[d.rd] = h.x[d.rs1] | BitField(h.x[d.rs2]).mask;
    return next(d, pc);
}

// ---- branches on an immediate: rs1 against imm5 (bits 24:20, sign-extended) ----
inline int32_t branch_imm5(uint32_t bits) { return int32_t(bits << 7) >> 27; }
GAP8_EXEC(p_beqimm) { return branch(h, d, pc, s(h.x[d.rs1]) == branch_imm5(d.bits)); }
GAP8_EXEC(p_bneimm) { return branch(h, d, pc, s(h.x[d.rs1]) != branch_imm5(d.bits)); }

} // namespace gap8::exec
