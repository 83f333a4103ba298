/* Every intrinsic of <gap8/xpulp.h> and the C hardware-loop macros of <gap8/hwloop.h>, once each, in
 * a function enc_<name>. Compiled to an object only; xpulp_encodings.cmake disassembles it and checks
 * each function's Xpulp word against xpulp_encodings.txt (MATCH/MASK of xpulpv2.md B4 and the
 * register and immediate fields).
 *
 * The wrappers pass their operands in a0, a1, a2 (x10, x11, x12) in argument order and return the
 * result in a0, so the expected fields say which operand went to rs1, rs2 and rD. Immediates are
 * asymmetric values (-3, 45, 5, ...) so that a misplaced or swapped bit shows. */
#include <gap8/hwloop.h>
#include <gap8/xpulp.h>

#include <stdint.h>

typedef gap8_v4s v4s;
typedef gap8_v4u v4u;
typedef gap8_v2s v2s;
typedef gap8_v2u v2u;

/* enc_<fn>(a, b) { return gap8_<fn>(a, b); } and friends. */
#define ENC1(fn, T, A)                                                                                       \
    T enc_##fn(A a) { return gap8_##fn(a); }
#define ENC2(fn, T, A, B)                                                                                    \
    T enc_##fn(A a, B b) { return gap8_##fn(a, b); }
#define ENC3(fn, T, A, B)                                                                                    \
    T enc_##fn(T d, A a, B b) { return gap8_##fn(d, a, b); }

/* Scalar ALU */
ENC3(mac, int32_t, int32_t, int32_t)
ENC3(msu, int32_t, int32_t, int32_t)
int32_t enc_clip(int32_t x) { return GAP8_CLIP(x, 8); }
uint32_t enc_clipu(int32_t x) { return GAP8_CLIPU(x, 9); }
ENC2(clipr, int32_t, int32_t, int32_t)
ENC2(clipur, uint32_t, int32_t, int32_t)
ENC1(abs, int32_t, int32_t)
ENC2(min, int32_t, int32_t, int32_t)
ENC2(minu, uint32_t, uint32_t, uint32_t)
ENC2(max, int32_t, int32_t, int32_t)
ENC2(maxu, uint32_t, uint32_t, uint32_t)
ENC1(ff1, uint32_t, uint32_t)
ENC1(fl1, uint32_t, uint32_t)
ENC1(clb, uint32_t, int32_t)
ENC1(cnt, uint32_t, uint32_t)
ENC1(exths, int32_t, int32_t)
ENC1(exthz, uint32_t, uint32_t)
ENC1(extbs, int32_t, int32_t)
ENC1(extbz, uint32_t, uint32_t)

/* Bit fields: size 5 at offset 3, i.e. Is3 = 4, Is2 = 3. */
int32_t enc_extract(int32_t x) { return GAP8_EXTRACT(x, 5, 3); }
uint32_t enc_extractu(uint32_t x) { return GAP8_EXTRACTU(x, 5, 3); }
uint32_t enc_insert(uint32_t d, uint32_t x) { return GAP8_INSERT(d, x, 5, 3); }
uint32_t enc_bclr(uint32_t x) { return GAP8_BCLR(x, 5, 3); }
uint32_t enc_bset(uint32_t x) { return GAP8_BSET(x, 5, 3); }
ENC2(extractr, int32_t, int32_t, uint32_t)
ENC2(extractur, uint32_t, uint32_t, uint32_t)
ENC2(bclrr, uint32_t, uint32_t, uint32_t)
ENC2(bsetr, uint32_t, uint32_t, uint32_t)

/* Normalised arithmetic, shift 5. */
int32_t enc_addn(int32_t a, int32_t b) { return GAP8_ADDN(a, b, 5); }
int32_t enc_mulsn(int32_t a, int32_t b) { return GAP8_MULSN(a, b, 5); }
int32_t enc_macsn(int32_t acc, int32_t a, int32_t b) { return GAP8_MACSN(acc, a, b, 5); }

/* Packed SIMD element-wise: vv, sc, sci (signed immediate -3, unsigned 45). */
#define ENC_ALU_S(op, OP)                                                                                    \
    ENC2(op##_b, v4s, v4s, v4s)                                                                              \
    ENC2(op##_h, v2s, v2s, v2s)                                                                              \
    ENC2(op##_sc_b, v4s, v4s, int32_t)                                                                       \
    ENC2(op##_sc_h, v2s, v2s, int32_t)                                                                       \
    v4s enc_##op##_sci_b(v4s a) { return GAP8_##OP##_SCI_B(a, -3); }                                         \
    v2s enc_##op##_sci_h(v2s a) { return GAP8_##OP##_SCI_H(a, -3); }
#define ENC_ALU_U(op, OP)                                                                                    \
    ENC2(op##_b, v4u, v4u, v4u)                                                                              \
    ENC2(op##_h, v2u, v2u, v2u)                                                                              \
    ENC2(op##_sc_b, v4u, v4u, uint32_t)                                                                      \
    ENC2(op##_sc_h, v2u, v2u, uint32_t)                                                                      \
    v4u enc_##op##_sci_b(v4u a) { return GAP8_##OP##_SCI_B(a, 45); }                                         \
    v2u enc_##op##_sci_h(v2u a) { return GAP8_##OP##_SCI_H(a, 45); }
ENC_ALU_S(add, ADD)
ENC_ALU_S(sub, SUB)
ENC_ALU_S(avg, AVG)
ENC_ALU_S(min, MIN)
ENC_ALU_S(max, MAX)
ENC_ALU_U(maxu, MAXU)
ENC_ALU_U(srl, SRL)
ENC_ALU_S(sra, SRA)
ENC_ALU_U(sll, SLL)
ENC1(abs_b, v4s, v4s)
ENC1(abs_h, v2s, v2s)

/* Element access: index 3 (.b) and 1 (.h). */
int32_t enc_extract_b(v4s v) { return GAP8_EXTRACT_B(v, 3); }
int32_t enc_extract_h(v2s v) { return GAP8_EXTRACT_H(v, 1); }
uint32_t enc_extractu_b(v4s v) { return GAP8_EXTRACTU_B(v, 3); }
uint32_t enc_extractu_h(v2s v) { return GAP8_EXTRACTU_H(v, 1); }
v4s enc_insert_b(v4s v, int32_t x) { return GAP8_INSERT_B(v, x, 3); }
v2s enc_insert_h(v2s v, int32_t x) { return GAP8_INSERT_H(v, x, 1); }

/* Dot products. */
#define ENC_DOT(op, OP, T, VA_B, VB_B, VA_H, VB_H, S, IMM)                                                   \
    ENC2(op##_b, T, VA_B, VB_B)                                                                              \
    ENC2(op##_h, T, VA_H, VB_H)                                                                              \
    ENC2(op##_sc_b, T, VA_B, S)                                                                              \
    ENC2(op##_sc_h, T, VA_H, S)                                                                              \
    T enc_##op##_sci_b(VA_B a) { return GAP8_##OP##_SCI_B(a, IMM); }                                         \
    T enc_##op##_sci_h(VA_H a) { return GAP8_##OP##_SCI_H(a, IMM); }
#define ENC_SDOT(op, OP, T, VA_B, VB_B, VA_H, VB_H, S, IMM)                                                  \
    ENC3(op##_b, T, VA_B, VB_B)                                                                              \
    ENC3(op##_h, T, VA_H, VB_H)                                                                              \
    ENC3(op##_sc_b, T, VA_B, S)                                                                              \
    ENC3(op##_sc_h, T, VA_H, S)                                                                              \
    T enc_##op##_sci_b(T d, VA_B a) { return GAP8_##OP##_SCI_B(d, a, IMM); }                                 \
    T enc_##op##_sci_h(T d, VA_H a) { return GAP8_##OP##_SCI_H(d, a, IMM); }
ENC_DOT(dotup, DOTUP, uint32_t, v4u, v4u, v2u, v2u, uint32_t, 45)
ENC_DOT(dotusp, DOTUSP, int32_t, v4u, v4s, v2u, v2s, int32_t, -3)
ENC_DOT(dotsp, DOTSP, int32_t, v4s, v4s, v2s, v2s, int32_t, -3)
ENC_SDOT(sdotup, SDOTUP, uint32_t, v4u, v4u, v2u, v2u, uint32_t, 45)
ENC_SDOT(sdotusp, SDOTUSP, int32_t, v4u, v4s, v2u, v2s, int32_t, -3)
ENC_SDOT(sdotsp, SDOTSP, int32_t, v4s, v4s, v2s, v2s, int32_t, -3)

/* Shuffles and packs. */
ENC3(shuffle2_b, v4s, v4s, v4u)
ENC3(shuffle2_h, v2s, v2s, v2u)
ENC2(pack_h, v2s, int32_t, int32_t)
ENC3(packhi_b, v4s, int32_t, int32_t)
ENC3(packlo_b, v4s, int32_t, int32_t)
ENC2(pack_h_h, v2s, v2s, v2s)
ENC2(pack_h_l, v2s, v2s, v2s)

/* Post-increment loads: p in a0, the loaded value stored to *out (a1), the new p returned in a0,
 * so rs1 = x10; increments 5 and -6 check the immediate's sign. */
#define ENC_LOAD_POSTINC(name, MACRO, imm)                                                                   \
    const int8_t* enc_##name(const int8_t* p, int32_t* out) {                                                \
        *out = (int32_t)MACRO(p, imm);                                                                       \
        return p;                                                                                            \
    }
ENC_LOAD_POSTINC(lb_postinc, GAP8_LB_POSTINC, 5)
ENC_LOAD_POSTINC(lbu_postinc, GAP8_LBU_POSTINC, 5)
ENC_LOAD_POSTINC(lh_postinc, GAP8_LH_POSTINC, -6)
ENC_LOAD_POSTINC(lhu_postinc, GAP8_LHU_POSTINC, -6)
ENC_LOAD_POSTINC(lw_postinc, GAP8_LW_POSTINC, 5)
#define ENC_STORE_POSTINC(name, MACRO, imm)                                                                  \
    int8_t* enc_##name(int8_t* p, int32_t v) {                                                               \
        MACRO(p, v, imm);                                                                                    \
        return p;                                                                                            \
    }
ENC_STORE_POSTINC(sb_postinc, GAP8_SB_POSTINC, 5)
ENC_STORE_POSTINC(sh_postinc, GAP8_SH_POSTINC, -6)
ENC_STORE_POSTINC(sw_postinc, GAP8_SW_POSTINC, 5)

/* Register post-increment: p in a0, increment in a1, out in a2. */
#define ENC_LOAD_POSTINC_R(name, MACRO)                                                                      \
    const int8_t* enc_##name(const int8_t* p, int32_t inc, int32_t* out) {                                   \
        *out = (int32_t)MACRO(p, inc);                                                                       \
        return p;                                                                                            \
    }
ENC_LOAD_POSTINC_R(lb_postinc_r, GAP8_LB_POSTINC_R)
ENC_LOAD_POSTINC_R(lbu_postinc_r, GAP8_LBU_POSTINC_R)
ENC_LOAD_POSTINC_R(lh_postinc_r, GAP8_LH_POSTINC_R)
ENC_LOAD_POSTINC_R(lhu_postinc_r, GAP8_LHU_POSTINC_R)
ENC_LOAD_POSTINC_R(lw_postinc_r, GAP8_LW_POSTINC_R)
/* p in a0, value in a1, increment in a2. */
#define ENC_STORE_POSTINC_R(name, MACRO)                                                                     \
    int8_t* enc_##name(int8_t* p, int32_t v, int32_t inc) {                                                  \
        MACRO(p, v, inc);                                                                                    \
        return p;                                                                                            \
    }
ENC_STORE_POSTINC_R(sb_postinc_r, GAP8_SB_POSTINC_R)
ENC_STORE_POSTINC_R(sh_postinc_r, GAP8_SH_POSTINC_R)
ENC_STORE_POSTINC_R(sw_postinc_r, GAP8_SW_POSTINC_R)

/* Register-register: base in a0, offset in a1 (value in a2). */
ENC2(lb_rr, int32_t, const void*, int32_t)
ENC2(lbu_rr, uint32_t, const void*, int32_t)
ENC2(lh_rr, int32_t, const void*, int32_t)
ENC2(lhu_rr, uint32_t, const void*, int32_t)
ENC2(lw_rr, int32_t, const void*, int32_t)
void enc_sb_rr(void* base, int32_t off, uint32_t v) { gap8_sb_rr(base, off, v); }
void enc_sh_rr(void* base, int32_t off, uint32_t v) { gap8_sh_rr(base, off, v); }
void enc_sw_rr(void* base, int32_t off, uint32_t v) { gap8_sw_rr(base, off, v); }

ENC1(elw, uint32_t, const volatile void*)

/* Hardware loops from C: n in a0; a 3-instruction body, so the end is 12 bytes after lp.setup
 * (uimm 6); the lp.setupi body has 2 instructions (end offset 8: uimmS 4) and 300 iterations. */
int32_t enc_hwloop_asm(uint32_t n, int32_t s) {
    __asm__ volatile(
        GAP8_HWLOOP_ASM(1, "%[n]", "addi %[s], %[s], 1\n\taddi %[s], %[s], 2\n\taddi %[s], %[s], 3")
        : [s] "+r"(s)
        : [n] "r"(n));
    return s;
}
int32_t enc_hwloopi_asm(int32_t s) {
    __asm__ volatile(GAP8_HWLOOPI_ASM(0, 300, "addi %[s], %[s], 1\n\taddi %[s], %[s], 2") : [s] "+r"(s));
    return s;
}

/* The other hardware-loop macros through their C copy (xpulp_encodings_hwloop.S checks the assembler
 * copy with the same offsets): n in a0. */
#define NOPS_3 "nop\n\tnop\n\tnop\n\t"
void enc_c_lp_setup(uint32_t n) {
    __asm__ volatile(
        ".option push\n\t.option norvc\n\tGAP8_LP_SETUP 0, %0, 1f\n\tnop\n\tnop\n1:\tnop\n\t.option pop"
        :
        : "r"(n));
}
void enc_c_lp_starti(void) {
    __asm__ volatile(".option push\n\t.option norvc\n\tGAP8_LP_STARTI 1, 1f\n\t" NOPS_3
                     "1:\tnop\n\t.option pop");
}
void enc_c_lp_endi(void) {
    __asm__ volatile(".option push\n\t.option norvc\n\tGAP8_LP_ENDI 0, 1f\n\tnop\n\t" NOPS_3
                     "1:\tnop\n\t.option pop");
}
void enc_c_lp_count(uint32_t n) { __asm__ volatile("GAP8_LP_COUNT 1, %0" : : "r"(n)); }
void enc_c_lp_counti(void) { __asm__ volatile("GAP8_LP_COUNTI 0, 2500"); }
