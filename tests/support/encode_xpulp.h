#pragma once
// Encoders for GAP8's Xpulpv2 / Xgap8 instructions, from the bit layouts of xpulpv2.md B4
// (not from the simulator's table).
#include <cstdint>

#include "tests/support/encode.h"

namespace gap8::test::xp {

constexpr uint32_t kOpV = 0x57, kOp = 0x33, kCustom0 = 0x0B, kCustom1 = 0x2B, kCustom2 = 0x5B;
constexpr uint32_t kLoad = 0x03, kStore = 0x23, kHwLoop = 0x7B;

// SIMD funct3: the mode.
constexpr uint32_t kH = 0, kB = 1, kScH = 4, kScB = 5, kSciH = 6, kSciB = 7;

/// Vector and .sc forms: funct6, bit 25 = 0, rs2, rs1, funct3, rd.
constexpr uint32_t pv_rr(uint32_t funct6, uint32_t funct3, uint32_t rd, uint32_t rs1, uint32_t rs2) {
    return funct6 << 26 | rs2 << 20 | rs1 << 15 | funct3 << 12 | rd << 7 | kOpV;
}
/// .sci forms: imm6[0] in bit 25, imm6[5:1] in bits 24:20.
constexpr uint32_t pv_sci(uint32_t funct6, uint32_t funct3, uint32_t rd, uint32_t rs1, int32_t imm6) {
    uint32_t u = uint32_t(imm6) & 63;
    return funct6 << 26 | (u & 1) << 25 | (u >> 1) << 20 | rs1 << 15 | funct3 << 12 | rd << 7 | kOpV;
}

/// OP-opcode R type with a funct7 (p.mac, p.min, p.clipr, p.extractr, ...).
constexpr uint32_t op_r(uint32_t funct7, uint32_t funct3, uint32_t rd, uint32_t rs1, uint32_t rs2) {
    return enc_r(funct7, rs2, rs1, funct3, rd, kOp);
}
/// p.clip / p.clipu: Is2 in the rs2 field.
constexpr uint32_t clip_imm(uint32_t funct3, uint32_t rd, uint32_t rs1, uint32_t is2) {
    return enc_r(0b0001010, is2, rs1, funct3, rd, kOp);
}
/// p.extract/extractu/insert/bclr/bset: bits 31:30 = 11, Is3 in 29:25, Is2 in 24:20.
constexpr uint32_t bitfield(uint32_t funct3, uint32_t rd, uint32_t rs1, uint32_t is3, uint32_t is2) {
    return 3u << 30 | is3 << 25 | is2 << 20 | rs1 << 15 | funct3 << 12 | rd << 7 | kOp;
}
/// p.addN (top 00, funct3 010), p.mulsN (10, 000), p.macsN (10, 001): Is3 in 29:25.
constexpr uint32_t norm(uint32_t top2, uint32_t funct3, uint32_t rd, uint32_t rs1, uint32_t rs2,
                        uint32_t is3) {
    return top2 << 30 | is3 << 25 | rs2 << 20 | rs1 << 15 | funct3 << 12 | rd << 7 | kCustom2;
}
/// p.beqimm (funct3 010) / p.bneimm (011): a B-type offset, imm5 in the rs2 field.
constexpr uint32_t branch_imm(uint32_t funct3, uint32_t rs1, int32_t imm5, int32_t offset) {
    return enc_b(offset, uint32_t(imm5) & 31, rs1, funct3);
}

// Loads: funct3 000 lb, 001 lh, 010 lw, 100 lbu, 101 lhu; register forms use funct7 instead.
constexpr uint32_t load_postinc(uint32_t funct3, uint32_t rd, uint32_t rs1, int32_t imm) {
    return enc_i(imm, rs1, funct3, rd, kCustom0);
}
constexpr uint32_t load_funct7(uint32_t funct3) {
    return funct3 == 0   ? 0b0000000
           : funct3 == 1 ? 0b0001000
           : funct3 == 2 ? 0b0010000
           : funct3 == 4 ? 0b0100000
                         : 0b0101000;
}
constexpr uint32_t load_postinc_reg(uint32_t funct3, uint32_t rd, uint32_t rs1, uint32_t rs2) {
    return enc_r(load_funct7(funct3), rs2, rs1, 7, rd, kCustom0);
}
constexpr uint32_t load_reg(uint32_t funct3, uint32_t rd, uint32_t rs1, uint32_t rs2) {
    return enc_r(load_funct7(funct3), rs2, rs1, 7, rd, kLoad);
}
constexpr uint32_t elw(uint32_t rd, uint32_t rs1, int32_t imm) { return enc_i(imm, rs1, 6, rd, kLoad); }

// Stores: funct3 000 sb, 001 sh, 010 sw; register forms 100 / 101 / 110 with rs3 in bits 11:7.
constexpr uint32_t store_postinc(uint32_t funct3, uint32_t rs2, uint32_t rs1, int32_t imm) {
    return enc_s(imm, rs2, rs1, funct3, kCustom1);
}
constexpr uint32_t store_postinc_reg(uint32_t funct3, uint32_t rs2, uint32_t rs1, uint32_t rs3) {
    return enc_r(0, rs2, rs1, funct3 + 4, rs3, kCustom1);
}
constexpr uint32_t store_reg(uint32_t funct3, uint32_t rs2, uint32_t rs1, uint32_t rs3) {
    return enc_r(0, rs2, rs1, funct3 + 4, rs3, kStore);
}

// Hardware loops: L in bit 7, uimm12 in 31:20, rs1 / uimmS in 19:15.
constexpr uint32_t hwloop(uint32_t funct3, uint32_t l, uint32_t uimm12, uint32_t rs1) {
    return uimm12 << 20 | rs1 << 15 | funct3 << 12 | l << 7 | kHwLoop;
}
/// lp.starti / lp.endi L, offset (bytes from this instruction, even).
constexpr uint32_t lp_starti(uint32_t l, uint32_t offset) { return hwloop(0, l, offset >> 1, 0); }
constexpr uint32_t lp_endi(uint32_t l, uint32_t offset) { return hwloop(1, l, offset >> 1, 0); }
constexpr uint32_t lp_count(uint32_t l, uint32_t rs1) { return hwloop(2, l, 0, rs1); }
constexpr uint32_t lp_counti(uint32_t l, uint32_t count) { return hwloop(3, l, count, 0); }
/// lp.setup L, rs1, end: the body is the next instruction up to pc + end_offset, inclusive.
constexpr uint32_t lp_setup(uint32_t l, uint32_t rs1, uint32_t end_offset) {
    return hwloop(4, l, end_offset >> 1, rs1);
}
constexpr uint32_t lp_setupi(uint32_t l, uint32_t count, uint32_t end_offset) {
    return hwloop(5, l, count, end_offset >> 1);
}

} // namespace gap8::test::xp
