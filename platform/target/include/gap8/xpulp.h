/* GAP8 Xpulpv2 / Xgap8 instructions as C intrinsics.
 *
 * clang 14 knows none of them, so each intrinsic is an inline-asm `.insn` that emits the GAP8
 * (RI5CY v2) encoding of xpulpv2.md B4; funct values B4 does not list come from
 * the GAP SDK's GVSoC decoder table (isa_riscv_gen.py, subsets pulp, pulp_v2, gap8). These are NOT
 * the CORE-V XCV (cv.*) encodings. tests/programs/xpulp_encodings.* checks every emitted word.
 *
 * Naming: gap8_<mnemonic without "p."/"pv.", '.' -> '_'> for functions, e.g. gap8_sdotsp_b emits
 * pv.sdotsp.b, gap8_dotsp_sc_h emits pv.dotsp.sc.h. An instruction with an immediate operand is an
 * upper-case macro (the immediate must be an integer constant; range checked at compile time), e.g.
 * GAP8_ADD_SCI_B(a, -3) emits pv.add.sci.b, GAP8_CLIP(x, 8) emits p.clip.
 *
 * Types: packed SIMD operands are GCC vectors (bit-casts of one 32-bit register; element 0 is the
 * least significant byte/half): gap8_v4s = 4 x int8, gap8_v4u = 4 x uint8, gap8_v2s = 2 x int16,
 * gap8_v2u = 2 x uint16. They convert to and from each other and uint32_t with a cast. Scalars are
 * int32_t (signed) or uint32_t (unsigned). ".sc" forms take the scalar in a register (its low
 * element is used), ".sci" forms a 6-bit immediate (signed -32..31 or unsigned 0..63, see the tables).
 *
 *   scalar ALU   p.mac p.msu            gap8_mac(acc, a, b) = acc + a*b, gap8_msu(acc, a, b) = acc - a*b
 *                p.clip p.clipu         GAP8_CLIP(x, n): clamp to [-2^(n-1), 2^(n-1)-1] (n = 8: int8)
 *                                       GAP8_CLIPU(x, n): clamp to [0, 2^(n-1)-1] (n = 9: uint8)
 *                p.clipr p.clipur       gap8_clipr(x, m): clamp to [-m-1, m]; gap8_clipur(x, m): [0, m]
 *                p.abs p.min p.minu p.max p.maxu              gap8_abs(x), gap8_min(a, b), ...
 *                p.exths p.exthz p.extbs p.extbz              gap8_exths(x), ...
 *                p.ff1 p.fl1 p.clb p.cnt                      gap8_ff1(x), ... (ff1, fl1: 32 for x == 0)
 *   bit fields   p.extract p.extractu p.insert p.bclr p.bset  GAP8_EXTRACT(x, size, off), ...
 *                p.extractr p.extractur p.bclrr p.bsetr       gap8_extractr(x, gap8_bitfield(size, off))
 *   normalised   p.addN p.mulsN p.macsN                       GAP8_ADDN(a, b, shift), ...
 *   packed SIMD  add sub avg min max sra (.sci signed)        gap8_add_b, gap8_add_sc_h, GAP8_ADD_SCI_B
 *   (.b and .h)  maxu srl sll (.sci unsigned)                 gap8_maxu_b, gap8_maxu_sc_b, GAP8_MAXU_SCI_B
 *                abs                                          gap8_abs_b(v), gap8_abs_h(v)
 *                extract extractu insert (element index)      GAP8_EXTRACT_B(v, i), GAP8_INSERT_H(v, x, i)
 *                dotup dotusp dotsp: vv, .sc, .sci            gap8_dotsp_b(a, b) = sum of a[i]*b[i]
 *                sdotup sdotusp sdotsp: vv, .sc, .sci         gap8_sdotsp_b(acc, a, b) = acc + sum ...
 *                shuffle2                                     gap8_shuffle2_b(d, a, sel)
 *                pack.h packhi.b packlo.b                     gap8_pack_h(hi, lo), gap8_packhi_b(d, a, b)
 *                pack.h.h pack.h.l (Xgap8)                    gap8_pack_h_h(a, b), gap8_pack_h_l(a, b)
 *   memory       p.lb p.lbu p.lh p.lhu p.lw rD, imm(rs1!)     GAP8_LW_POSTINC(p, imm), ...
 *                p.sb p.sh p.sw rs2, imm(rs1!)                GAP8_SW_POSTINC(p, value, imm), ...
 *                p.l* rD, rs2(rs1!), p.s* rs2, rs3(rs1!)      GAP8_LW_POSTINC_R(p, inc), ...
 *                p.l* rD, rs2(rs1), p.s* rs2, rs3(rs1)        gap8_lw_rr(base, off), gap8_sw_rr(base, off, v)
 *                p.elw rD, 0(rs1)                             gap8_elw(addr): sleeps on the event unit
 *
 * Hardware loops are in <gap8/hwloop.h>. Not covered: p.beqimm/p.bneimm (branches are the compiler's),
 * pv.cmp*, pv.and/or/xor, pv.shuffle, the other p.mul/mac variants.
 *
 * Semantics, as GVSoC implements them: element arithmetic wraps (pv.add.b of 127 and 1 is -128; pv.avg
 * is (a + b) >> 1 on the wrapped element sum); shift amounts use the low 3 (.b) or 4 (.h) bits;
 * pv.abs of -128 is -128; p.addN/mulsN/macsN shift arithmetically; p.mulsN/macsN multiply the signed
 * low halves. The macros evaluate their pointer-lvalue arguments more than once: pass plain variables.
 */
#ifndef GAP8_XPULP_H
#define GAP8_XPULP_H

#include <stdint.h>

typedef int8_t gap8_v4s __attribute__((vector_size(4)));
typedef uint8_t gap8_v4u __attribute__((vector_size(4)));
typedef int16_t gap8_v2s __attribute__((vector_size(4)));
typedef uint16_t gap8_v2u __attribute__((vector_size(4)));

#ifdef __cplusplus
#define GAP8_XP_ASSERT_(cond, msg) static_assert(cond, msg)
#else
#define GAP8_XP_ASSERT_(cond, msg) _Static_assert(cond, msg)
#endif
#define GAP8_XP_RANGE_(v, lo, hi, what) GAP8_XP_ASSERT_((v) >= (lo) && (v) <= (hi), what " out of range")

/* ---- Scalar ALU (opcode 0x33) ----------------------------------------------------------------- */

/* rD = op(rs1, rs2): .insn r 0x33, funct3, funct7. */
#define GAP8_XP_RR_(name, f3, f7, T, A, B)                                                                   \
    static inline T name(A a, B b) {                                                                         \
        uint32_t r;                                                                                          \
        __asm__(".insn r 0x33, " #f3 ", " #f7 ", %0, %1, %2"                                                 \
                : "=r"(r)                                                                                    \
                : "r"((uint32_t)a), "r"((uint32_t)b));                                                       \
        return (T)r;                                                                                         \
    }
/* rD = op(rs1), rs2 field 0. */
#define GAP8_XP_R1_(name, f3, f7, T, A)                                                                      \
    static inline T name(A a) {                                                                              \
        uint32_t r;                                                                                          \
        __asm__(".insn r 0x33, " #f3 ", " #f7 ", %0, %1, x0" : "=r"(r) : "r"((uint32_t)a));                  \
        return (T)r;                                                                                         \
    }

/// p.mac rD, rs1, rs2: acc + a * b (low 32 bits).
static inline int32_t gap8_mac(int32_t acc, int32_t a, int32_t b) {
    __asm__(".insn r 0x33, 0, 0x21, %0, %1, %2" : "+r"(acc) : "r"(a), "r"(b));
    return acc;
}
/// p.msu rD, rs1, rs2: acc - a * b (low 32 bits).
static inline int32_t gap8_msu(int32_t acc, int32_t a, int32_t b) {
    __asm__(".insn r 0x33, 1, 0x21, %0, %1, %2" : "+r"(acc) : "r"(a), "r"(b));
    return acc;
}

/* clang-format off */
GAP8_XP_RR_(gap8_clipr, 5, 0x0a, int32_t, int32_t, int32_t)    /* p.clipr:  clamp a to [-b-1, b] */
GAP8_XP_RR_(gap8_clipur, 6, 0x0a, uint32_t, int32_t, int32_t)  /* p.clipur: clamp a to [0, b] */
GAP8_XP_RR_(gap8_min, 4, 0x02, int32_t, int32_t, int32_t)      /* p.min */
GAP8_XP_RR_(gap8_minu, 5, 0x02, uint32_t, uint32_t, uint32_t)  /* p.minu */
GAP8_XP_RR_(gap8_max, 6, 0x02, int32_t, int32_t, int32_t)      /* p.max */
GAP8_XP_RR_(gap8_maxu, 7, 0x02, uint32_t, uint32_t, uint32_t)  /* p.maxu */
GAP8_XP_R1_(gap8_abs, 0, 0x02, int32_t, int32_t)               /* p.abs */
GAP8_XP_R1_(gap8_ff1, 0, 0x08, uint32_t, uint32_t)             /* p.ff1: lowest set bit, 32 if none */
GAP8_XP_R1_(gap8_fl1, 1, 0x08, uint32_t, uint32_t)             /* p.fl1: highest set bit, 32 if none */
GAP8_XP_R1_(gap8_clb, 2, 0x08, uint32_t, int32_t)              /* p.clb: leading sign bits - 1, 0 for 0 */
GAP8_XP_R1_(gap8_cnt, 3, 0x08, uint32_t, uint32_t)             /* p.cnt: population count */
GAP8_XP_R1_(gap8_exths, 4, 0x08, int32_t, int32_t)             /* p.exths: sign-extend bits 15:0 */
GAP8_XP_R1_(gap8_exthz, 5, 0x08, uint32_t, uint32_t)           /* p.exthz: zero-extend bits 15:0 */
GAP8_XP_R1_(gap8_extbs, 6, 0x08, int32_t, int32_t)             /* p.extbs: sign-extend bits 7:0 */
GAP8_XP_R1_(gap8_extbz, 7, 0x08, uint32_t, uint32_t)           /* p.extbz: zero-extend bits 7:0 */
/* clang-format on */

/* Immediate in the rs2 field: .insn r with the register number x<imm>. */
#define GAP8_XP_RI5_(f3, f7, T, x, imm)                                                                      \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(imm, 0, 31, "immediate");                                                             \
        uint32_t r_;                                                                                         \
        __asm__(".insn r 0x33, " #f3 ", " #f7 ", %0, %1, x%2" : "=r"(r_) : "r"((uint32_t)(x)), "i"(imm));    \
        (T) r_;                                                                                              \
    })
/// p.clip rD, rs1, n: x clamped to [-2^(n-1), 2^(n-1)-1] (n = 8 clamps to int8). int32_t.
#define GAP8_CLIP(x, n) GAP8_XP_RI5_(1, 0x0a, int32_t, x, n)
/// p.clipu rD, rs1, n: x clamped to [0, 2^(n-1)-1] (n = 9 clamps to uint8). uint32_t.
#define GAP8_CLIPU(x, n) GAP8_XP_RI5_(2, 0x0a, uint32_t, x, n)

/* ---- Bit fields (opcode 0x33): size bits from bit off; the instruction's Is3 is size - 1 ----------- */

/* funct7 = 0b11 << 5 | (size - 1), rs2 field = off. */
#define GAP8_XP_BITFIELD_(f3, T, x, size, off)                                                               \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(size, 1, 32, "bit-field size");                                                       \
        GAP8_XP_RANGE_(off, 0, 31, "bit-field offset");                                                      \
        uint32_t r_;                                                                                         \
        __asm__(".insn r 0x33, " #f3 ", 0x60 | %2, %0, %1, x%3"                                              \
                : "=r"(r_)                                                                                   \
                : "r"((uint32_t)(x)), "i"((size)-1), "i"(off));                                              \
        (T) r_;                                                                                              \
    })
/// p.extract rD, rs1, size-1, off: bits [off+size-1:off] of x, sign-extended.
#define GAP8_EXTRACT(x, size, off) GAP8_XP_BITFIELD_(0, int32_t, x, size, off)
/// p.extractu rD, rs1, size-1, off: bits [off+size-1:off] of x, zero-extended.
#define GAP8_EXTRACTU(x, size, off) GAP8_XP_BITFIELD_(1, uint32_t, x, size, off)
/// p.bclr rD, rs1, size-1, off: x with bits [off+size-1:off] cleared.
#define GAP8_BCLR(x, size, off) GAP8_XP_BITFIELD_(3, uint32_t, x, size, off)
/// p.bset rD, rs1, size-1, off: x with bits [off+size-1:off] set.
#define GAP8_BSET(x, size, off) GAP8_XP_BITFIELD_(4, uint32_t, x, size, off)
/// p.insert rD, rs1, size-1, off: dst with bits [off+size-1:off] replaced by the low size bits of src.
#define GAP8_INSERT(dst, src, size, off)                                                                     \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(size, 1, 32, "bit-field size");                                                       \
        GAP8_XP_RANGE_(off, 0, 31, "bit-field offset");                                                      \
        uint32_t r_ = (uint32_t)(dst);                                                                       \
        __asm__(".insn r 0x33, 2, 0x60 | %2, %0, %1, x%3"                                                    \
                : "+r"(r_)                                                                                   \
                : "r"((uint32_t)(src)), "i"((size)-1), "i"(off));                                            \
        r_;                                                                                                  \
    })

/// The rs2 operand of the register bit-field forms: (size - 1) << 5 | off.
static inline uint32_t gap8_bitfield(uint32_t size, uint32_t off) { return (size - 1) << 5 | off; }

/* clang-format off */
GAP8_XP_RR_(gap8_extractr, 0, 0x40, int32_t, int32_t, uint32_t)    /* p.extractr: field in rs2 */
GAP8_XP_RR_(gap8_extractur, 1, 0x40, uint32_t, uint32_t, uint32_t) /* p.extractur */
GAP8_XP_RR_(gap8_bclrr, 3, 0x40, uint32_t, uint32_t, uint32_t)     /* p.bclrr */
GAP8_XP_RR_(gap8_bsetr, 4, 0x40, uint32_t, uint32_t, uint32_t)     /* p.bsetr */
/* clang-format on */

/* ---- Normalised arithmetic (opcode 0x5b): funct7 = f2 << 5 | shift ------------------------------- */

/// p.addN rD, rs1, rs2, shift: (a + b) >> shift (arithmetic).
#define GAP8_ADDN(a, b, shift)                                                                               \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(shift, 0, 31, "shift");                                                               \
        uint32_t r_;                                                                                         \
        __asm__(".insn r 0x5b, 2, 0x00 | %3, %0, %1, %2"                                                     \
                : "=r"(r_)                                                                                   \
                : "r"((uint32_t)(a)), "r"((uint32_t)(b)), "i"(shift));                                       \
        (int32_t) r_;                                                                                        \
    })
/// p.mulsN rD, rs1, rs2, shift: (int16(a) * int16(b)) >> shift (arithmetic).
#define GAP8_MULSN(a, b, shift)                                                                              \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(shift, 0, 31, "shift");                                                               \
        uint32_t r_;                                                                                         \
        __asm__(".insn r 0x5b, 0, 0x40 | %3, %0, %1, %2"                                                     \
                : "=r"(r_)                                                                                   \
                : "r"((uint32_t)(a)), "r"((uint32_t)(b)), "i"(shift));                                       \
        (int32_t) r_;                                                                                        \
    })
/// p.macsN rD, rs1, rs2, shift: (acc + int16(a) * int16(b)) >> shift (arithmetic).
#define GAP8_MACSN(acc, a, b, shift)                                                                         \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(shift, 0, 31, "shift");                                                               \
        uint32_t r_ = (uint32_t)(acc);                                                                       \
        __asm__(".insn r 0x5b, 1, 0x40 | %3, %0, %1, %2"                                                     \
                : "+r"(r_)                                                                                   \
                : "r"((uint32_t)(a)), "r"((uint32_t)(b)), "i"(shift));                                       \
        (int32_t) r_;                                                                                        \
    })

/* ---- Packed SIMD (opcode 0x57) ----------------------------------------------------------------------
 * funct7 = funct6 << 1 (bit 25 is 0 in vv and sc forms); funct3: 000 .h, 001 .b, 100 .sc.h, 101 .sc.b,
 * 110 .sci.h, 111 .sci.b. A .sci immediate imm6 is split: imm6[5:1] in the rs2 field, imm6[0] in bit 25. */

/* rD = op(rs1, rs2). */
#define GAP8_PV_RR_(name, f3, f7, T, A, B)                                                                   \
    static inline T name(A a, B b) {                                                                         \
        uint32_t r;                                                                                          \
        __asm__(".insn r 0x57, " #f3 ", " #f7 ", %0, %1, %2"                                                 \
                : "=r"(r)                                                                                    \
                : "r"((uint32_t)a), "r"((uint32_t)b));                                                       \
        return (T)r;                                                                                         \
    }
/* rD = op(rD, rs1, rs2): the instruction reads rD (accumulate or merge). */
#define GAP8_PV_RRR_(name, f3, f7, T, A, B)                                                                  \
    static inline T name(T d, A a, B b) {                                                                    \
        uint32_t r = (uint32_t)d;                                                                            \
        __asm__(".insn r 0x57, " #f3 ", " #f7 ", %0, %1, %2"                                                 \
                : "+r"(r)                                                                                    \
                : "r"((uint32_t)a), "r"((uint32_t)b));                                                       \
        return (T)r;                                                                                         \
    }
/* rD = op(rs1, imm6) and rD = op(rD, rs1, imm6). */
#define GAP8_PV_SCI_(f3, f7, T, a, imm, lo, hi)                                                              \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(imm, lo, hi, ".sci immediate");                                                       \
        uint32_t r_;                                                                                         \
        __asm__(".insn r 0x57, " #f3 ", " #f7 " | %3, %0, %1, x%2"                                           \
                : "=r"(r_)                                                                                   \
                : "r"((uint32_t)(a)), "i"(((imm)&0x3f) >> 1), "i"((imm)&1));                                 \
        (T) r_;                                                                                              \
    })
#define GAP8_PV_SCI_ACC_(f3, f7, T, d, a, imm, lo, hi)                                                       \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(imm, lo, hi, ".sci immediate");                                                       \
        uint32_t r_ = (uint32_t)(d);                                                                         \
        __asm__(".insn r 0x57, " #f3 ", " #f7 " | %3, %0, %1, x%2"                                           \
                : "+r"(r_)                                                                                   \
                : "r"((uint32_t)(a)), "i"(((imm)&0x3f) >> 1), "i"((imm)&1));                                 \
        (T) r_;                                                                                              \
    })
#define GAP8_PV_SCI_S_(f3, f7, T, a, imm) GAP8_PV_SCI_(f3, f7, T, a, imm, -32, 31)
#define GAP8_PV_SCI_U_(f3, f7, T, a, imm) GAP8_PV_SCI_(f3, f7, T, a, imm, 0, 63)
#define GAP8_PV_SCI_ACC_S_(f3, f7, T, d, a, imm) GAP8_PV_SCI_ACC_(f3, f7, T, d, a, imm, -32, 31)
#define GAP8_PV_SCI_ACC_U_(f3, f7, T, d, a, imm) GAP8_PV_SCI_ACC_(f3, f7, T, d, a, imm, 0, 63)

/* clang-format off */
/* Element-wise ALU: vv and .sc functions, .sci macros. */
GAP8_PV_RR_(gap8_add_b, 1, 0x00, gap8_v4s, gap8_v4s, gap8_v4s)     /* pv.add.b */
GAP8_PV_RR_(gap8_add_h, 0, 0x00, gap8_v2s, gap8_v2s, gap8_v2s)     /* pv.add.h */
GAP8_PV_RR_(gap8_add_sc_b, 5, 0x00, gap8_v4s, gap8_v4s, int32_t)   /* pv.add.sc.b */
GAP8_PV_RR_(gap8_add_sc_h, 4, 0x00, gap8_v2s, gap8_v2s, int32_t)   /* pv.add.sc.h */
#define GAP8_ADD_SCI_B(a, imm) GAP8_PV_SCI_S_(7, 0x00, gap8_v4s, a, imm) /* pv.add.sci.b */
#define GAP8_ADD_SCI_H(a, imm) GAP8_PV_SCI_S_(6, 0x00, gap8_v2s, a, imm) /* pv.add.sci.h */

GAP8_PV_RR_(gap8_sub_b, 1, 0x04, gap8_v4s, gap8_v4s, gap8_v4s)     /* pv.sub.b */
GAP8_PV_RR_(gap8_sub_h, 0, 0x04, gap8_v2s, gap8_v2s, gap8_v2s)     /* pv.sub.h */
GAP8_PV_RR_(gap8_sub_sc_b, 5, 0x04, gap8_v4s, gap8_v4s, int32_t)   /* pv.sub.sc.b */
GAP8_PV_RR_(gap8_sub_sc_h, 4, 0x04, gap8_v2s, gap8_v2s, int32_t)   /* pv.sub.sc.h */
#define GAP8_SUB_SCI_B(a, imm) GAP8_PV_SCI_S_(7, 0x04, gap8_v4s, a, imm) /* pv.sub.sci.b */
#define GAP8_SUB_SCI_H(a, imm) GAP8_PV_SCI_S_(6, 0x04, gap8_v2s, a, imm) /* pv.sub.sci.h */

GAP8_PV_RR_(gap8_avg_b, 1, 0x08, gap8_v4s, gap8_v4s, gap8_v4s)     /* pv.avg.b */
GAP8_PV_RR_(gap8_avg_h, 0, 0x08, gap8_v2s, gap8_v2s, gap8_v2s)     /* pv.avg.h */
GAP8_PV_RR_(gap8_avg_sc_b, 5, 0x08, gap8_v4s, gap8_v4s, int32_t)   /* pv.avg.sc.b */
GAP8_PV_RR_(gap8_avg_sc_h, 4, 0x08, gap8_v2s, gap8_v2s, int32_t)   /* pv.avg.sc.h */
#define GAP8_AVG_SCI_B(a, imm) GAP8_PV_SCI_S_(7, 0x08, gap8_v4s, a, imm) /* pv.avg.sci.b */
#define GAP8_AVG_SCI_H(a, imm) GAP8_PV_SCI_S_(6, 0x08, gap8_v2s, a, imm) /* pv.avg.sci.h */

GAP8_PV_RR_(gap8_min_b, 1, 0x10, gap8_v4s, gap8_v4s, gap8_v4s)     /* pv.min.b */
GAP8_PV_RR_(gap8_min_h, 0, 0x10, gap8_v2s, gap8_v2s, gap8_v2s)     /* pv.min.h */
GAP8_PV_RR_(gap8_min_sc_b, 5, 0x10, gap8_v4s, gap8_v4s, int32_t)   /* pv.min.sc.b */
GAP8_PV_RR_(gap8_min_sc_h, 4, 0x10, gap8_v2s, gap8_v2s, int32_t)   /* pv.min.sc.h */
#define GAP8_MIN_SCI_B(a, imm) GAP8_PV_SCI_S_(7, 0x10, gap8_v4s, a, imm) /* pv.min.sci.b */
#define GAP8_MIN_SCI_H(a, imm) GAP8_PV_SCI_S_(6, 0x10, gap8_v2s, a, imm) /* pv.min.sci.h */

GAP8_PV_RR_(gap8_max_b, 1, 0x18, gap8_v4s, gap8_v4s, gap8_v4s)     /* pv.max.b */
GAP8_PV_RR_(gap8_max_h, 0, 0x18, gap8_v2s, gap8_v2s, gap8_v2s)     /* pv.max.h */
GAP8_PV_RR_(gap8_max_sc_b, 5, 0x18, gap8_v4s, gap8_v4s, int32_t)   /* pv.max.sc.b */
GAP8_PV_RR_(gap8_max_sc_h, 4, 0x18, gap8_v2s, gap8_v2s, int32_t)   /* pv.max.sc.h */
#define GAP8_MAX_SCI_B(a, imm) GAP8_PV_SCI_S_(7, 0x18, gap8_v4s, a, imm) /* pv.max.sci.b */
#define GAP8_MAX_SCI_H(a, imm) GAP8_PV_SCI_S_(6, 0x18, gap8_v2s, a, imm) /* pv.max.sci.h */

GAP8_PV_RR_(gap8_maxu_b, 1, 0x1c, gap8_v4u, gap8_v4u, gap8_v4u)    /* pv.maxu.b */
GAP8_PV_RR_(gap8_maxu_h, 0, 0x1c, gap8_v2u, gap8_v2u, gap8_v2u)    /* pv.maxu.h */
GAP8_PV_RR_(gap8_maxu_sc_b, 5, 0x1c, gap8_v4u, gap8_v4u, uint32_t) /* pv.maxu.sc.b */
GAP8_PV_RR_(gap8_maxu_sc_h, 4, 0x1c, gap8_v2u, gap8_v2u, uint32_t) /* pv.maxu.sc.h */
#define GAP8_MAXU_SCI_B(a, imm) GAP8_PV_SCI_U_(7, 0x1c, gap8_v4u, a, imm) /* pv.maxu.sci.b */
#define GAP8_MAXU_SCI_H(a, imm) GAP8_PV_SCI_U_(6, 0x1c, gap8_v2u, a, imm) /* pv.maxu.sci.h */

GAP8_PV_RR_(gap8_srl_b, 1, 0x20, gap8_v4u, gap8_v4u, gap8_v4u)     /* pv.srl.b */
GAP8_PV_RR_(gap8_srl_h, 0, 0x20, gap8_v2u, gap8_v2u, gap8_v2u)     /* pv.srl.h */
GAP8_PV_RR_(gap8_srl_sc_b, 5, 0x20, gap8_v4u, gap8_v4u, uint32_t)  /* pv.srl.sc.b */
GAP8_PV_RR_(gap8_srl_sc_h, 4, 0x20, gap8_v2u, gap8_v2u, uint32_t)  /* pv.srl.sc.h */
#define GAP8_SRL_SCI_B(a, imm) GAP8_PV_SCI_U_(7, 0x20, gap8_v4u, a, imm) /* pv.srl.sci.b */
#define GAP8_SRL_SCI_H(a, imm) GAP8_PV_SCI_U_(6, 0x20, gap8_v2u, a, imm) /* pv.srl.sci.h */

GAP8_PV_RR_(gap8_sra_b, 1, 0x24, gap8_v4s, gap8_v4s, gap8_v4s)     /* pv.sra.b */
GAP8_PV_RR_(gap8_sra_h, 0, 0x24, gap8_v2s, gap8_v2s, gap8_v2s)     /* pv.sra.h */
GAP8_PV_RR_(gap8_sra_sc_b, 5, 0x24, gap8_v4s, gap8_v4s, int32_t)   /* pv.sra.sc.b */
GAP8_PV_RR_(gap8_sra_sc_h, 4, 0x24, gap8_v2s, gap8_v2s, int32_t)   /* pv.sra.sc.h */
#define GAP8_SRA_SCI_B(a, imm) GAP8_PV_SCI_S_(7, 0x24, gap8_v4s, a, imm) /* pv.sra.sci.b */
#define GAP8_SRA_SCI_H(a, imm) GAP8_PV_SCI_S_(6, 0x24, gap8_v2s, a, imm) /* pv.sra.sci.h */

GAP8_PV_RR_(gap8_sll_b, 1, 0x28, gap8_v4u, gap8_v4u, gap8_v4u)     /* pv.sll.b */
GAP8_PV_RR_(gap8_sll_h, 0, 0x28, gap8_v2u, gap8_v2u, gap8_v2u)     /* pv.sll.h */
GAP8_PV_RR_(gap8_sll_sc_b, 5, 0x28, gap8_v4u, gap8_v4u, uint32_t)  /* pv.sll.sc.b */
GAP8_PV_RR_(gap8_sll_sc_h, 4, 0x28, gap8_v2u, gap8_v2u, uint32_t)  /* pv.sll.sc.h */
#define GAP8_SLL_SCI_B(a, imm) GAP8_PV_SCI_U_(7, 0x28, gap8_v4u, a, imm) /* pv.sll.sci.b */
#define GAP8_SLL_SCI_H(a, imm) GAP8_PV_SCI_U_(6, 0x28, gap8_v2u, a, imm) /* pv.sll.sci.h */
/* clang-format on */

/// pv.abs.b rD, rs1 (rs2 field 0): element-wise |a|.
static inline gap8_v4s gap8_abs_b(gap8_v4s a) {
    uint32_t r;
    __asm__(".insn r 0x57, 1, 0x38, %0, %1, x0" : "=r"(r) : "r"((uint32_t)a));
    return (gap8_v4s)r;
}
/// pv.abs.h rD, rs1 (rs2 field 0): element-wise |a|.
static inline gap8_v2s gap8_abs_h(gap8_v2s a) {
    uint32_t r;
    __asm__(".insn r 0x57, 0, 0x38, %0, %1, x0" : "=r"(r) : "r"((uint32_t)a));
    return (gap8_v2s)r;
}

/* Element access (.sci encoding, the immediate is the element index). */
/// pv.extract.b rD, rs1, i: element i of v, sign-extended (int32_t).
#define GAP8_EXTRACT_B(v, i) GAP8_PV_SCI_(7, 0x3c, int32_t, v, i, 0, 3)
/// pv.extract.h rD, rs1, i: element i of v, sign-extended (int32_t).
#define GAP8_EXTRACT_H(v, i) GAP8_PV_SCI_(6, 0x3c, int32_t, v, i, 0, 1)
/// pv.extractu.b rD, rs1, i: element i of v, zero-extended (uint32_t).
#define GAP8_EXTRACTU_B(v, i) GAP8_PV_SCI_(7, 0x48, uint32_t, v, i, 0, 3)
/// pv.extractu.h rD, rs1, i: element i of v, zero-extended (uint32_t).
#define GAP8_EXTRACTU_H(v, i) GAP8_PV_SCI_(6, 0x48, uint32_t, v, i, 0, 1)
/// pv.insert.b rD, rs1, i: v with element i replaced by the low byte of x.
#define GAP8_INSERT_B(v, x, i) GAP8_PV_SCI_ACC_(7, 0x58, gap8_v4s, v, x, i, 0, 3)
/// pv.insert.h rD, rs1, i: v with element i replaced by the low half of x.
#define GAP8_INSERT_H(v, x, i) GAP8_PV_SCI_ACC_(6, 0x58, gap8_v2s, v, x, i, 0, 1)

/* clang-format off */
/* Dot products: rD = sum a[i] * b[i]; .sc: b[i] = the low element of the scalar. */
GAP8_PV_RR_(gap8_dotup_b, 1, 0x40, uint32_t, gap8_v4u, gap8_v4u)     /* pv.dotup.b */
GAP8_PV_RR_(gap8_dotup_h, 0, 0x40, uint32_t, gap8_v2u, gap8_v2u)     /* pv.dotup.h */
GAP8_PV_RR_(gap8_dotup_sc_b, 5, 0x40, uint32_t, gap8_v4u, uint32_t)  /* pv.dotup.sc.b */
GAP8_PV_RR_(gap8_dotup_sc_h, 4, 0x40, uint32_t, gap8_v2u, uint32_t)  /* pv.dotup.sc.h */
#define GAP8_DOTUP_SCI_B(a, imm) GAP8_PV_SCI_U_(7, 0x40, uint32_t, a, imm) /* pv.dotup.sci.b */
#define GAP8_DOTUP_SCI_H(a, imm) GAP8_PV_SCI_U_(6, 0x40, uint32_t, a, imm) /* pv.dotup.sci.h */

GAP8_PV_RR_(gap8_dotusp_b, 1, 0x44, int32_t, gap8_v4u, gap8_v4s)     /* pv.dotusp.b: unsigned a, signed b */
GAP8_PV_RR_(gap8_dotusp_h, 0, 0x44, int32_t, gap8_v2u, gap8_v2s)     /* pv.dotusp.h */
GAP8_PV_RR_(gap8_dotusp_sc_b, 5, 0x44, int32_t, gap8_v4u, int32_t)   /* pv.dotusp.sc.b */
GAP8_PV_RR_(gap8_dotusp_sc_h, 4, 0x44, int32_t, gap8_v2u, int32_t)   /* pv.dotusp.sc.h */
#define GAP8_DOTUSP_SCI_B(a, imm) GAP8_PV_SCI_S_(7, 0x44, int32_t, a, imm) /* pv.dotusp.sci.b */
#define GAP8_DOTUSP_SCI_H(a, imm) GAP8_PV_SCI_S_(6, 0x44, int32_t, a, imm) /* pv.dotusp.sci.h */

GAP8_PV_RR_(gap8_dotsp_b, 1, 0x4c, int32_t, gap8_v4s, gap8_v4s)      /* pv.dotsp.b */
GAP8_PV_RR_(gap8_dotsp_h, 0, 0x4c, int32_t, gap8_v2s, gap8_v2s)      /* pv.dotsp.h */
GAP8_PV_RR_(gap8_dotsp_sc_b, 5, 0x4c, int32_t, gap8_v4s, int32_t)    /* pv.dotsp.sc.b */
GAP8_PV_RR_(gap8_dotsp_sc_h, 4, 0x4c, int32_t, gap8_v2s, int32_t)    /* pv.dotsp.sc.h */
#define GAP8_DOTSP_SCI_B(a, imm) GAP8_PV_SCI_S_(7, 0x4c, int32_t, a, imm) /* pv.dotsp.sci.b */
#define GAP8_DOTSP_SCI_H(a, imm) GAP8_PV_SCI_S_(6, 0x4c, int32_t, a, imm) /* pv.dotsp.sci.h */

/* Sum of dot products: rD = acc + sum a[i] * b[i]. */
GAP8_PV_RRR_(gap8_sdotup_b, 1, 0x50, uint32_t, gap8_v4u, gap8_v4u)    /* pv.sdotup.b */
GAP8_PV_RRR_(gap8_sdotup_h, 0, 0x50, uint32_t, gap8_v2u, gap8_v2u)    /* pv.sdotup.h */
GAP8_PV_RRR_(gap8_sdotup_sc_b, 5, 0x50, uint32_t, gap8_v4u, uint32_t) /* pv.sdotup.sc.b */
GAP8_PV_RRR_(gap8_sdotup_sc_h, 4, 0x50, uint32_t, gap8_v2u, uint32_t) /* pv.sdotup.sc.h */
#define GAP8_SDOTUP_SCI_B(acc, a, imm) /* pv.sdotup.sci.b */ \
    GAP8_PV_SCI_ACC_U_(7, 0x50, uint32_t, acc, a, imm)
#define GAP8_SDOTUP_SCI_H(acc, a, imm) /* pv.sdotup.sci.h */ \
    GAP8_PV_SCI_ACC_U_(6, 0x50, uint32_t, acc, a, imm)

GAP8_PV_RRR_(gap8_sdotusp_b, 1, 0x54, int32_t, gap8_v4u, gap8_v4s)    /* pv.sdotusp.b */
GAP8_PV_RRR_(gap8_sdotusp_h, 0, 0x54, int32_t, gap8_v2u, gap8_v2s)    /* pv.sdotusp.h */
GAP8_PV_RRR_(gap8_sdotusp_sc_b, 5, 0x54, int32_t, gap8_v4u, int32_t)  /* pv.sdotusp.sc.b */
GAP8_PV_RRR_(gap8_sdotusp_sc_h, 4, 0x54, int32_t, gap8_v2u, int32_t)  /* pv.sdotusp.sc.h */
#define GAP8_SDOTUSP_SCI_B(acc, a, imm) /* pv.sdotusp.sci.b */ \
    GAP8_PV_SCI_ACC_S_(7, 0x54, int32_t, acc, a, imm)
#define GAP8_SDOTUSP_SCI_H(acc, a, imm) /* pv.sdotusp.sci.h */ \
    GAP8_PV_SCI_ACC_S_(6, 0x54, int32_t, acc, a, imm)

GAP8_PV_RRR_(gap8_sdotsp_b, 1, 0x5c, int32_t, gap8_v4s, gap8_v4s)     /* pv.sdotsp.b */
GAP8_PV_RRR_(gap8_sdotsp_h, 0, 0x5c, int32_t, gap8_v2s, gap8_v2s)     /* pv.sdotsp.h */
GAP8_PV_RRR_(gap8_sdotsp_sc_b, 5, 0x5c, int32_t, gap8_v4s, int32_t)   /* pv.sdotsp.sc.b */
GAP8_PV_RRR_(gap8_sdotsp_sc_h, 4, 0x5c, int32_t, gap8_v2s, int32_t)   /* pv.sdotsp.sc.h */
#define GAP8_SDOTSP_SCI_B(acc, a, imm) /* pv.sdotsp.sci.b */ \
    GAP8_PV_SCI_ACC_S_(7, 0x5c, int32_t, acc, a, imm)
#define GAP8_SDOTSP_SCI_H(acc, a, imm) /* pv.sdotsp.sci.h */ \
    GAP8_PV_SCI_ACC_S_(6, 0x5c, int32_t, acc, a, imm)
/* clang-format on */

/* Shuffles and packs. */
/// pv.shuffle2.b rD, rs1, rs2: byte i = (sel[i] bit 2 ? a : d)[sel[i] & 3].
GAP8_PV_RRR_(gap8_shuffle2_b, 1, 0x64, gap8_v4s, gap8_v4s, gap8_v4u)
/// pv.shuffle2.h rD, rs1, rs2: half i = (sel[i] bit 1 ? a : d)[sel[i] & 1].
GAP8_PV_RRR_(gap8_shuffle2_h, 0, 0x64, gap8_v2s, gap8_v2s, gap8_v2u)
/// pv.pack.h rD, rs1, rs2: {hi[15:0], lo[15:0]}, i.e. element 1 = hi, element 0 = lo.
GAP8_PV_RR_(gap8_pack_h, 0, 0x68, gap8_v2s, int32_t, int32_t)
/// pv.packhi.b rD, rs1, rs2: d with byte 3 = a[7:0] and byte 2 = b[7:0] (bytes 1, 0 kept).
GAP8_PV_RRR_(gap8_packhi_b, 1, 0x6c, gap8_v4s, int32_t, int32_t)
/// pv.packlo.b rD, rs1, rs2: d with byte 1 = a[7:0] and byte 0 = b[7:0] (bytes 3, 2 kept).
GAP8_PV_RRR_(gap8_packlo_b, 1, 0x70, gap8_v4s, int32_t, int32_t)
/// pv.pack.h.h rD, rs1, rs2 (Xgap8): {a[31:16], b[31:16]}, the upper halves.
GAP8_PV_RR_(gap8_pack_h_h, 6, 0x68, gap8_v2s, gap8_v2s, gap8_v2s)
/// pv.pack.h.l rD, rs1, rs2 (Xgap8): {a[15:0], b[15:0]}, the lower halves.
GAP8_PV_RR_(gap8_pack_h_l, 4, 0x68, gap8_v2s, gap8_v2s, gap8_v2s)

/* ---- Loads and stores ---------------------------------------------------------------------------
 * Post-increment (imm: opcode 0x0b loads / 0x2b stores, funct3 = size; reg: funct3 111 loads with
 * funct7 = size code, funct3 1xx stores with the increment register in bits 11:7) and reg-reg
 * (LOAD 0x03 funct3 111, STORE 0x23 funct3 1xx). p is a pointer lvalue of any type; it advances by
 * imm (or inc) BYTES. The "m" operands tell the compiler which bytes are accessed. */

#define GAP8_XP_MEM_(p, n) (*(const char(*)[n])(const void*)(p))
#define GAP8_XP_MEMW_(p, n) (*(char(*)[n])(void*)(p))

#define GAP8_XP_LOAD_POSTINC_(f3, n, T, p, imm)                                                              \
    __extension__({                                                                                          \
        GAP8_XP_RANGE_(imm, -2048, 2047, "post-increment");                                                  \
        uint32_t v_;                                                                                         \
        __asm__(".insn i 0x0b, " #f3 ", %0, %2(%1)"                                                          \
                : "=r"(v_), "+r"(p)                                                                          \
                : "i"(imm), "m"(GAP8_XP_MEM_(p, n)));                                                        \
        (T) v_;                                                                                              \
    })
/// p.lb rD, imm(rs1!): the byte at p, sign-extended; then p += imm bytes.
#define GAP8_LB_POSTINC(p, imm) GAP8_XP_LOAD_POSTINC_(0, 1, int32_t, p, imm)
/// p.lbu rD, imm(rs1!): the byte at p, zero-extended; then p += imm bytes.
#define GAP8_LBU_POSTINC(p, imm) GAP8_XP_LOAD_POSTINC_(4, 1, uint32_t, p, imm)
/// p.lh rD, imm(rs1!): the half at p, sign-extended; then p += imm bytes.
#define GAP8_LH_POSTINC(p, imm) GAP8_XP_LOAD_POSTINC_(1, 2, int32_t, p, imm)
/// p.lhu rD, imm(rs1!): the half at p, zero-extended; then p += imm bytes.
#define GAP8_LHU_POSTINC(p, imm) GAP8_XP_LOAD_POSTINC_(5, 2, uint32_t, p, imm)
/// p.lw rD, imm(rs1!): the word at p; then p += imm bytes. int32_t (cast for a vector).
#define GAP8_LW_POSTINC(p, imm) GAP8_XP_LOAD_POSTINC_(2, 4, int32_t, p, imm)

#define GAP8_XP_STORE_POSTINC_(f3, n, p, value, imm)                                                         \
    do {                                                                                                     \
        GAP8_XP_RANGE_(imm, -2048, 2047, "post-increment");                                                  \
        __asm__(".insn s 0x2b, " #f3 ", %2, %3(%0)"                                                          \
                : "+r"(p), "=m"(GAP8_XP_MEMW_(p, n))                                                         \
                : "r"((uint32_t)(value)), "i"(imm));                                                         \
    } while (0)
/// p.sb rs2, imm(rs1!): stores the low byte of value at p; then p += imm bytes.
#define GAP8_SB_POSTINC(p, value, imm) GAP8_XP_STORE_POSTINC_(0, 1, p, value, imm)
/// p.sh rs2, imm(rs1!): stores the low half of value at p; then p += imm bytes.
#define GAP8_SH_POSTINC(p, value, imm) GAP8_XP_STORE_POSTINC_(1, 2, p, value, imm)
/// p.sw rs2, imm(rs1!): stores value at p; then p += imm bytes.
#define GAP8_SW_POSTINC(p, value, imm) GAP8_XP_STORE_POSTINC_(2, 4, p, value, imm)

#define GAP8_XP_LOAD_POSTINC_R_(f7, n, T, p, inc)                                                            \
    __extension__({                                                                                          \
        uint32_t v_;                                                                                         \
        __asm__(".insn r 0x0b, 7, " #f7 ", %0, %1, %2"                                                       \
                : "=r"(v_), "+r"(p)                                                                          \
                : "r"((int32_t)(inc)), "m"(GAP8_XP_MEM_(p, n)));                                             \
        (T) v_;                                                                                              \
    })
/// p.lb rD, rs2(rs1!): as GAP8_LB_POSTINC, the increment (bytes) in a register.
#define GAP8_LB_POSTINC_R(p, inc) GAP8_XP_LOAD_POSTINC_R_(0x00, 1, int32_t, p, inc)
/// p.lbu rD, rs2(rs1!)
#define GAP8_LBU_POSTINC_R(p, inc) GAP8_XP_LOAD_POSTINC_R_(0x20, 1, uint32_t, p, inc)
/// p.lh rD, rs2(rs1!)
#define GAP8_LH_POSTINC_R(p, inc) GAP8_XP_LOAD_POSTINC_R_(0x08, 2, int32_t, p, inc)
/// p.lhu rD, rs2(rs1!)
#define GAP8_LHU_POSTINC_R(p, inc) GAP8_XP_LOAD_POSTINC_R_(0x28, 2, uint32_t, p, inc)
/// p.lw rD, rs2(rs1!)
#define GAP8_LW_POSTINC_R(p, inc) GAP8_XP_LOAD_POSTINC_R_(0x10, 4, int32_t, p, inc)

#define GAP8_XP_STORE_POSTINC_R_(f3, n, p, value, inc)                                                       \
    do {                                                                                                     \
        __asm__(".insn r 0x2b, " #f3 ", 0, %3, %0, %2"                                                       \
                : "+r"(p), "=m"(GAP8_XP_MEMW_(p, n))                                                         \
                : "r"((uint32_t)(value)), "r"((int32_t)(inc)));                                              \
    } while (0)
/// p.sb rs2, rs3(rs1!): as GAP8_SB_POSTINC, the increment (bytes) in a register.
#define GAP8_SB_POSTINC_R(p, value, inc) GAP8_XP_STORE_POSTINC_R_(4, 1, p, value, inc)
/// p.sh rs2, rs3(rs1!)
#define GAP8_SH_POSTINC_R(p, value, inc) GAP8_XP_STORE_POSTINC_R_(5, 2, p, value, inc)
/// p.sw rs2, rs3(rs1!)
#define GAP8_SW_POSTINC_R(p, value, inc) GAP8_XP_STORE_POSTINC_R_(6, 4, p, value, inc)

/* Register-register addressing: the access is at (char *)base + off. A "memory" clobber rather than
 * an "m" operand, which would make the compiler compute base + off in a register for nothing. */
#define GAP8_XP_LOAD_RR_(name, f7, T)                                                                        \
    static inline T name(const void* base, int32_t off) {                                                    \
        uint32_t v;                                                                                          \
        __asm__(".insn r 0x03, 7, " #f7 ", %0, %1, %2" : "=r"(v) : "r"(base), "r"(off) : "memory");          \
        return (T)v;                                                                                         \
    }
/* clang-format off */
GAP8_XP_LOAD_RR_(gap8_lb_rr, 0x00, int32_t)   /* p.lb rD, rs2(rs1) */
GAP8_XP_LOAD_RR_(gap8_lbu_rr, 0x20, uint32_t) /* p.lbu rD, rs2(rs1) */
GAP8_XP_LOAD_RR_(gap8_lh_rr, 0x08, int32_t)   /* p.lh rD, rs2(rs1) */
GAP8_XP_LOAD_RR_(gap8_lhu_rr, 0x28, uint32_t) /* p.lhu rD, rs2(rs1) */
GAP8_XP_LOAD_RR_(gap8_lw_rr, 0x10, int32_t)   /* p.lw rD, rs2(rs1) */
/* clang-format on */

#define GAP8_XP_STORE_RR_(name, f3)                                                                          \
    static inline void name(void* base, int32_t off, uint32_t value) {                                       \
        __asm__ volatile(".insn r 0x23, " #f3 ", 0, %1, %0, %2"                                              \
                         :                                                                                   \
                         : "r"(base), "r"(off), "r"(value)                                                   \
                         : "memory");                                                                        \
    }
GAP8_XP_STORE_RR_(gap8_sb_rr, 4) /* p.sb rs2, rs3(rs1): the low byte of value at base + off */
GAP8_XP_STORE_RR_(gap8_sh_rr, 5) /* p.sh rs2, rs3(rs1) */
GAP8_XP_STORE_RR_(gap8_sw_rr, 6) /* p.sw rs2, rs3(rs1) */

/// p.elw rD, 0(rs1): a load that puts the core to sleep until the event unit answers (cluster
/// event-unit addresses); an ordinary load elsewhere. Volatile, and a compiler memory barrier.
static inline uint32_t gap8_elw(const volatile void* addr) {
    uint32_t v;
    __asm__ volatile(".insn i 0x03, 6, %0, 0(%1)" : "=r"(v) : "r"(addr) : "memory");
    return v;
}

#endif
