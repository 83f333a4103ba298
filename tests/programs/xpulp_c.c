/* The Xpulpv2/Xgap8 intrinsics of <gap8/xpulp.h> and the hardware loops of <gap8/hwloop.h> from C
 * (and from assembly, xpulp_c_loops.S), each result against a plain-C reference: one line per check,
 * "ok" or "WRONG" (then the expected value). The references follow GVSoC's semantics (see xpulp.h);
 * operands avoid the cases where implementations might differ (pv.avg overflow, out-of-range shifts).
 * Exits with the number of failures. */
#include <gap8/hwloop.h>
#include <gap8/runtime.h>
#include <gap8/xpulp.h>

#include <stdint.h>

typedef gap8_v4s v4s;
typedef gap8_v4u v4u;
typedef gap8_v2s v2s;
typedef gap8_v2u v2u;

int32_t hwloop_sum(const int32_t* p, uint32_t n);
int32_t hwloop_row_max(const int32_t* p, uint32_t rows, uint32_t cols, int32_t* max);
int32_t hwloopi_sum8(const int32_t* p);
int32_t hwloop_sum_split(const int32_t* p, uint32_t n);

static int failures;

static void check(const char* what, uint32_t got, uint32_t want) {
    printf("%-34s 0x%08x %11d %s\n", what, (unsigned)got, (int)got, got == want ? "ok" : "WRONG");
    if (got != want) {
        printf("%-34s 0x%08x %11d\n", "  expected", (unsigned)want, (int)want);
        failures++;
    }
}
#define CHECKV(what, got, want) check(what, (uint32_t)(got), (uint32_t)(want))

/* ---- plain-C references -------------------------------------------------------------------- */

static int32_t clamp(int32_t x, int32_t lo, int32_t hi) { return x < lo ? lo : x > hi ? hi : x; }
static uint32_t ref_ff1(uint32_t x) {
    for (uint32_t i = 0; i < 32; i++)
        if (x >> i & 1) return i;
    return 32;
}
static uint32_t ref_fl1(uint32_t x) {
    for (int i = 31; i >= 0; i--)
        if (x >> i & 1) return (uint32_t)i;
    return 32;
}
static uint32_t ref_cnt(uint32_t x) {
    uint32_t n = 0;
    for (; x; x >>= 1)
        n += x & 1;
    return n;
}
/* Leading bits equal to the sign bit, minus one (0 for 0): GCC's __builtin_clrsb. */
static uint32_t ref_clb(int32_t x) {
    if (x == 0) return 0;
    uint32_t u = x < 0 ? ~(uint32_t)x : (uint32_t)x, n = 0;
    for (int i = 30; i >= 0 && !(u >> i & 1); i--)
        n++;
    return n;
}
static uint32_t field_mask(int size, int off) { return (size == 32 ? ~0u : (1u << size) - 1) << off; }
static int32_t ref_extract(uint32_t x, int size, int off) {
    return (int32_t)(x << (32 - size - off)) >> (32 - size);
}

/* Element-wise references, element by element (no reliance on vector arithmetic semantics). */
static v4s ref_map_b(v4s a, v4s b, int op) {
    v4s r;
    for (int i = 0; i < 4; i++) {
        int x = a[i], y = b[i];
        int v = op == '+'   ? x + y
                : op == '-' ? x - y
                : op == 'a' ? (x + y) >> 1
                : op == '<' ? (x < y ? x : y)
                : op == '>' ? (x > y ? x : y)
                : op == 'r' ? x >> (y & 7)
                : op == '|' ? (x < 0 ? -x : x)
                            : 0;
        r[i] = (int8_t)v;
    }
    return r;
}
static v2s ref_map_h(v2s a, v2s b, int op) {
    v2s r;
    for (int i = 0; i < 2; i++) {
        int x = a[i], y = b[i];
        int v = op == '+'   ? x + y
                : op == '-' ? x - y
                : op == 'a' ? (x + y) >> 1
                : op == '<' ? (x < y ? x : y)
                : op == '>' ? (x > y ? x : y)
                : op == 'r' ? x >> (y & 15)
                : op == '|' ? (x < 0 ? -x : x)
                            : 0;
        r[i] = (int16_t)v;
    }
    return r;
}
static v4s splat_b(int x) { return (v4s){(int8_t)x, (int8_t)x, (int8_t)x, (int8_t)x}; }
static v2s splat_h(int x) { return (v2s){(int16_t)x, (int16_t)x}; }
static int32_t ref_dotsp_b(v4s a, v4s b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }
static int32_t ref_dotusp_b(v4u a, v4s b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }
static uint32_t ref_dotup_b(v4u a, v4u b) {
    return (uint32_t)(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
}
static int32_t ref_dotsp_h(v2s a, v2s b) { return a[0] * b[0] + a[1] * b[1]; }
static uint32_t ref_dotup_h(v2u a, v2u b) { return (uint32_t)a[0] * b[0] + (uint32_t)a[1] * b[1]; }

/* ---- the tests ---------------------------------------------------------------------------- */

static void test_scalar(void) {
    static const int32_t clip_in[] = {-1000, -129, -128, -65, 0, 64, 127, 128, 1000};
    char what[40];
    CHECKV("p.mac 1000 + -7*300", gap8_mac(1000, -7, 300), -1100);
    CHECKV("p.msu 1000 - -7*300", gap8_msu(1000, -7, 300), 3100);
    for (unsigned i = 0; i < sizeof clip_in / sizeof clip_in[0]; i++) {
        int32_t x = clip_in[i];
        snprintf(what, sizeof what, "p.clip %d, 8", (int)x);
        CHECKV(what, GAP8_CLIP(x, 8), clamp(x, -128, 127));
        snprintf(what, sizeof what, "p.clipu %d, 9", (int)x);
        CHECKV(what, GAP8_CLIPU(x, 9), clamp(x, 0, 255));
        snprintf(what, sizeof what, "p.clipr %d, 100", (int)x);
        CHECKV(what, gap8_clipr(x, 100), clamp(x, -101, 100));
        snprintf(what, sizeof what, "p.clipur %d, 100", (int)x);
        CHECKV(what, gap8_clipur(x, 100), clamp(x, 0, 100));
    }
    CHECKV("p.abs -5", gap8_abs(-5), 5);
    CHECKV("p.abs 7", gap8_abs(7), 7);
    CHECKV("p.min -3, 5", gap8_min(-3, 5), -3);
    CHECKV("p.max -3, 5", gap8_max(-3, 5), 5);
    CHECKV("p.minu 0xfffffffd, 5", gap8_minu(0xfffffffdu, 5), 5);
    CHECKV("p.maxu 0xfffffffd, 5", gap8_maxu(0xfffffffdu, 5), 0xfffffffdu);
    CHECKV("p.exths 0x00018001", gap8_exths(0x00018001), (int16_t)0x8001);
    CHECKV("p.exthz 0x00018001", gap8_exthz(0x00018001), 0x8001);
    CHECKV("p.extbs 0x12345680", gap8_extbs(0x12345680), (int8_t)0x80);
    CHECKV("p.extbz 0x12345680", gap8_extbz(0x12345680), 0x80);
    static const uint32_t bits_in[] = {0x00f00000, 0x00000001, 0x80000000, 0,
                                       0xffff0000, 0x000000ff, 0x0f0f1234};
    for (unsigned i = 0; i < sizeof bits_in / sizeof bits_in[0]; i++) {
        uint32_t x = bits_in[i];
        snprintf(what, sizeof what, "p.ff1 0x%08x", (unsigned)x);
        CHECKV(what, gap8_ff1(x), ref_ff1(x));
        snprintf(what, sizeof what, "p.fl1 0x%08x", (unsigned)x);
        CHECKV(what, gap8_fl1(x), ref_fl1(x));
        snprintf(what, sizeof what, "p.clb 0x%08x", (unsigned)x);
        CHECKV(what, gap8_clb((int32_t)x), ref_clb((int32_t)x));
        snprintf(what, sizeof what, "p.cnt 0x%08x", (unsigned)x);
        CHECKV(what, gap8_cnt(x), ref_cnt(x));
    }
}

static void test_bits(void) {
    const uint32_t x = 0x9abcdef1;
    CHECKV("p.extract x, 5, 3", GAP8_EXTRACT(x, 5, 3), ref_extract(x, 5, 3));
    CHECKV("p.extract x, 4, 28", GAP8_EXTRACT(x, 4, 28), ref_extract(x, 4, 28));
    CHECKV("p.extractu x, 5, 3", GAP8_EXTRACTU(x, 5, 3), (x >> 3) & 31);
    CHECKV("p.extractu x, 32, 0", GAP8_EXTRACTU(x, 32, 0), x);
    CHECKV("p.insert x, 0x15, 5, 3", GAP8_INSERT(x, 0x15, 5, 3), (x & ~field_mask(5, 3)) | 0x15u << 3);
    CHECKV("p.bclr x, 8, 4", GAP8_BCLR(x, 8, 4), x & ~field_mask(8, 4));
    CHECKV("p.bset x, 8, 4", GAP8_BSET(x, 8, 4), x | field_mask(8, 4));
    CHECKV("p.extractr x, (6, 10)", gap8_extractr((int32_t)x, gap8_bitfield(6, 10)), ref_extract(x, 6, 10));
    CHECKV("p.extractur x, (6, 10)", gap8_extractur(x, gap8_bitfield(6, 10)), (x >> 10) & 63);
    CHECKV("p.bclrr x, (3, 29)", gap8_bclrr(x, gap8_bitfield(3, 29)), x & ~field_mask(3, 29));
    CHECKV("p.bsetr x, (3, 1)", gap8_bsetr(x, gap8_bitfield(3, 1)), x | field_mask(3, 1));
    CHECKV("p.addN -1000, 37, 3", GAP8_ADDN(-1000, 37, 3), (-1000 + 37) >> 3);
    CHECKV("p.mulsN 0x1234ff00, 0x7fff0003, 2", GAP8_MULSN(0x1234ff00, 0x7fff0003, 2), (-256 * 3) >> 2);
    CHECKV("p.macsN 1000, -300, 400, 4", GAP8_MACSN(1000, -300, 400, 4), (1000 + -300 * 400) >> 4);
}

static void test_simd(void) {
    const v4s a = {100, -50, 127, -128}, b = {27, 60, 1, -1}, small = {10, -20, 30, -40}, sh = {1, 2, 3, 7};
    const v2s ha = {30000, -12345}, hb = {2767, -20000}, hsmall = {1000, -3000}, hsh = {1, 15};
    const v4u ua = {200, 3, 255, 17}, ub = {100, 250, 2, 17};
    const v2u uha = {60000, 7}, uhb = {5000, 9};
    CHECKV("pv.add.b (wraps)", gap8_add_b(a, b), ref_map_b(a, b, '+'));
    CHECKV("pv.add.h (wraps)", gap8_add_h(ha, hb), ref_map_h(ha, hb, '+'));
    CHECKV("pv.add.sc.b 0x12345603", gap8_add_sc_b(a, 0x12345603), ref_map_b(a, splat_b(3), '+'));
    CHECKV("pv.add.sci.h -3", GAP8_ADD_SCI_H(ha, -3), ref_map_h(ha, splat_h(-3), '+'));
    CHECKV("pv.sub.b", gap8_sub_b(a, b), ref_map_b(a, b, '-'));
    CHECKV("pv.sub.sc.h 0x0001fffe", gap8_sub_sc_h(ha, 0x0001fffe), ref_map_h(ha, splat_h(-2), '-'));
    CHECKV("pv.sub.sci.b 31", GAP8_SUB_SCI_B(small, 31), ref_map_b(small, splat_b(31), '-'));
    CHECKV("pv.avg.b", gap8_avg_b(small, b), ref_map_b(small, b, 'a'));
    CHECKV("pv.avg.h", gap8_avg_h(hsmall, hb), ref_map_h(hsmall, hb, 'a'));
    CHECKV("pv.avg.sci.b -7", GAP8_AVG_SCI_B(small, -7), ref_map_b(small, splat_b(-7), 'a'));
    CHECKV("pv.min.b", gap8_min_b(a, b), ref_map_b(a, b, '<'));
    CHECKV("pv.min.h", gap8_min_h(ha, hb), ref_map_h(ha, hb, '<'));
    CHECKV("pv.min.sci.b -32", GAP8_MIN_SCI_B(a, -32), ref_map_b(a, splat_b(-32), '<'));
    CHECKV("pv.max.b", gap8_max_b(a, b), ref_map_b(a, b, '>'));
    CHECKV("pv.max.sc.h 0x7fff0000", gap8_max_sc_h(ha, 0x7fff0000), ref_map_h(ha, splat_h(0), '>'));
    CHECKV("pv.max.sci.b 0 (relu)", GAP8_MAX_SCI_B(a, 0), ref_map_b(a, splat_b(0), '>'));
    CHECKV("pv.maxu.b", gap8_maxu_b(ua, ub), ((v4u){200, 250, 255, 17}));
    CHECKV("pv.maxu.h", gap8_maxu_h(uha, uhb), ((v2u){60000, 9}));
    CHECKV("pv.maxu.sci.b 63", GAP8_MAXU_SCI_B(ua, 63), ((v4u){200, 63, 255, 63}));
    CHECKV("pv.srl.b", gap8_srl_b(ua, (v4u){1, 0, 7, 4}), ((v4u){100, 3, 1, 1}));
    CHECKV("pv.srl.sci.h 4", GAP8_SRL_SCI_H(uha, 4), ((v2u){60000 >> 4, 0}));
    CHECKV("pv.sra.b", gap8_sra_b(a, sh), ref_map_b(a, sh, 'r'));
    CHECKV("pv.sra.h", gap8_sra_h(ha, hsh), ref_map_h(ha, hsh, 'r'));
    CHECKV("pv.sra.sc.b 2", gap8_sra_sc_b(a, 2), ref_map_b(a, splat_b(2), 'r'));
    CHECKV("pv.sll.b", gap8_sll_b(ua, (v4u){1, 6, 0, 3}), ((v4u){144, 192, 255, 136}));
    CHECKV("pv.sll.sci.h 3", GAP8_SLL_SCI_H(uha, 3), ((v2u){(uint16_t)(60000 << 3), 56}));
    CHECKV("pv.abs.b (-128 stays)", gap8_abs_b(a), ref_map_b(a, a, '|'));
    CHECKV("pv.abs.h", gap8_abs_h(ha), ref_map_h(ha, ha, '|'));
    CHECKV("pv.extract.b 3", GAP8_EXTRACT_B(a, 3), -128);
    CHECKV("pv.extract.h 1", GAP8_EXTRACT_H(ha, 1), -12345);
    CHECKV("pv.extractu.b 3", GAP8_EXTRACTU_B(a, 3), 128);
    CHECKV("pv.extractu.h 1", GAP8_EXTRACTU_H(ha, 1), 65536 - 12345);
    CHECKV("pv.insert.b 2", GAP8_INSERT_B(a, 0x1234, 2), ((v4s){100, -50, 0x34, -128}));
    CHECKV("pv.insert.h 0", GAP8_INSERT_H(ha, -2, 0), ((v2s){-2, -12345}));
}

static void test_dot(void) {
    const v4s a = {100, -50, 127, -128}, b = {27, 60, -1, -128};
    const v4u ua = {200, 3, 255, 17}, ub = {100, 250, 2, 17};
    const v2s ha = {30000, -12345}, hb = {2767, -2};
    const v2u uha = {60000, 7}, uhb = {5000, 9};
    CHECKV("pv.dotsp.b", gap8_dotsp_b(a, b), ref_dotsp_b(a, b));
    CHECKV("pv.dotsp.h", gap8_dotsp_h(ha, hb), ref_dotsp_h(ha, hb));
    CHECKV("pv.dotsp.sc.b 0x7f00fffd", gap8_dotsp_sc_b(a, 0x7f00fffd), ref_dotsp_b(a, splat_b(-3)));
    CHECKV("pv.dotsp.sci.h -32", GAP8_DOTSP_SCI_H(ha, -32), ref_dotsp_h(ha, splat_h(-32)));
    CHECKV("pv.dotup.b", gap8_dotup_b(ua, ub), ref_dotup_b(ua, ub));
    CHECKV("pv.dotup.h", gap8_dotup_h(uha, uhb), ref_dotup_h(uha, uhb));
    CHECKV("pv.dotup.sci.b 45", GAP8_DOTUP_SCI_B(ua, 45), ref_dotup_b(ua, (v4u){45, 45, 45, 45}));
    CHECKV("pv.dotusp.b", gap8_dotusp_b(ua, b), ref_dotusp_b(ua, b));
    CHECKV("pv.dotusp.h", gap8_dotusp_h(uha, hb), (int32_t)uha[0] * hb[0] + (int32_t)uha[1] * hb[1]);
    CHECKV("pv.dotusp.sc.b -1", gap8_dotusp_sc_b(ua, -1), -(200 + 3 + 255 + 17));
    CHECKV("pv.sdotsp.b 1000 +", gap8_sdotsp_b(1000, a, b), 1000 + ref_dotsp_b(a, b));
    CHECKV("pv.sdotsp.h -5 +", gap8_sdotsp_h(-5, ha, hb), -5 + ref_dotsp_h(ha, hb));
    CHECKV("pv.sdotsp.sc.h 7 + (sc 3)", gap8_sdotsp_sc_h(7, ha, 3), 7 + ref_dotsp_h(ha, splat_h(3)));
    CHECKV("pv.sdotsp.sci.b 7 + (sci -3)", GAP8_SDOTSP_SCI_B(7, a, -3), 7 + ref_dotsp_b(a, splat_b(-3)));
    CHECKV("pv.sdotup.b 1 +", gap8_sdotup_b(1, ua, ub), 1 + ref_dotup_b(ua, ub));
    CHECKV("pv.sdotup.h 1 +", gap8_sdotup_h(1, uha, uhb), 1 + ref_dotup_h(uha, uhb));
    CHECKV("pv.sdotusp.b -9 +", gap8_sdotusp_b(-9, ua, b), -9 + ref_dotusp_b(ua, b));
    CHECKV("pv.sdotusp.sci.b -9 + (sci 5)", GAP8_SDOTUSP_SCI_B(-9, ua, 5), -9 + ref_dotusp_b(ua, splat_b(5)));
}

static void test_pack(void) {
    const v4s d = {1, 2, 3, 4}, a = {10, 20, 30, 40};
    const v2s ha = {0x1111, 0x2222}, hb = {0x3333, 0x4444};
    /* selector bit 2 (.b) / bit 1 (.h) picks a over d, the low bits the element */
    CHECKV("pv.shuffle2.b", gap8_shuffle2_b(d, a, (v4u){7, 0, 5, 2}), ((v4s){40, 1, 20, 3}));
    CHECKV("pv.shuffle2.h", gap8_shuffle2_h(ha, hb, (v2u){1, 2}), ((v2s){0x2222, 0x3333}));
    CHECKV("pv.pack.h 0x1234abcd, 0x5678ef01", gap8_pack_h(0x1234abcd, 0x5678ef01), 0xabcdef01u);
    CHECKV("pv.packhi.b", gap8_packhi_b(d, 0x77, 0x166), ((v4s){1, 2, 0x66, 0x77}));
    CHECKV("pv.packlo.b", gap8_packlo_b(d, 0x77, 0x166), ((v4s){0x66, 0x77, 3, 4}));
    CHECKV("pv.pack.h.h", gap8_pack_h_h(ha, hb), ((v2s){0x4444, 0x2222}));
    CHECKV("pv.pack.h.l", gap8_pack_h_l(ha, hb), ((v2s){0x3333, 0x1111}));
}

static int8_t dot_a[64], dot_b[64];

/* int8 dot product of n bytes (n a multiple of 4): C loop over pv.sdotsp.b. */
static int32_t dot_sdotsp(const int8_t* a, const int8_t* b, uint32_t n) {
    int32_t acc = 0;
    for (uint32_t i = 0; i < n; i += 4)
        acc = gap8_sdotsp_b(acc, (v4s)GAP8_LW_POSTINC(a, 4), (v4s)GAP8_LW_POSTINC(b, 4));
    return acc;
}
/* The same as a hardware loop in inline asm: p.lw, p.lw, pv.sdotsp.b per 4 bytes (n >= 4). */
static int32_t dot_hwloop(const int8_t* a, const int8_t* b, uint32_t n) {
    int32_t acc = 0;
    uint32_t x, y, words = n / 4;
    __asm__ volatile(GAP8_HWLOOP_ASM(0, "%[n]",
                                     ".insn i 0x0b, 2, %[x], 4(%[a])\n\t"         /* p.lw x, 4(a!) */
                                     ".insn i 0x0b, 2, %[y], 4(%[b])\n\t"         /* p.lw y, 4(b!) */
                                     ".insn r 0x57, 1, 0x5c, %[acc], %[x], %[y]") /* pv.sdotsp.b */
                     : [acc] "+r"(acc), [a] "+r"(a), [b] "+r"(b), [x] "=&r"(x), [y] "=&r"(y)
                     : [n] "r"(words)
                     : "memory");
    return acc;
}

static void test_kernels_and_hwloops(void) {
    uint32_t seed = 12345;
    int32_t ref = 0;
    for (int i = 0; i < 64; i++) {
        seed = seed * 1103515245u + 12345u;
        dot_a[i] = (int8_t)(seed >> 16);
        seed = seed * 1103515245u + 12345u;
        dot_b[i] = (int8_t)(seed >> 16);
        ref += dot_a[i] * dot_b[i];
    }
    CHECKV("int8 dot 64: C loop of pv.sdotsp.b", dot_sdotsp(dot_a, dot_b, 64), ref);
    CHECKV("int8 dot 64: hwloop p.lw+sdotsp", dot_hwloop(dot_a, dot_b, 64), ref);

    static int32_t words[12] = {5, -7, 11, 1000, -2000, 3, 8, 13, 21, -34, 55, 89};
    int32_t sum12 = 0, sum8 = 0, want_max[3], sum_max = 0;
    for (int i = 0; i < 12; i++)
        sum12 += words[i];
    for (int i = 0; i < 8; i++)
        sum8 += words[i];
    for (int r = 0; r < 3; r++) {
        want_max[r] = words[4 * r];
        for (int c = 1; c < 4; c++)
            want_max[r] = words[4 * r + c] > want_max[r] ? words[4 * r + c] : want_max[r];
        sum_max += want_max[r];
    }
    CHECKV("hwloop sum 12 (lp.setup, .S)", hwloop_sum(words, 12), sum12);
    CHECKV("hwloop sum 1", hwloop_sum(words, 1), words[0]);
    CHECKV("hwloop sum 0 (skipped)", hwloop_sum(words, 0), 0);
    CHECKV("hwloopi sum 8 (lp.setupi, .S)", hwloopi_sum8(words), sum8);
    CHECKV("hwloop 3+5 (starti,endi,count[i])", hwloop_sum_split(words, 3), sum8);
    int32_t max[3] = {0, 0, 0};
    CHECKV("nested hwloop: sum of row maxima", hwloop_row_max(words, 3, 4, max), sum_max);
    for (int r = 0; r < 3; r++)
        CHECKV("nested hwloop: row maximum", max[r], want_max[r]);
}

/* Little-endian reads and writes of a byte buffer: the references of the load/store tests. */
static uint32_t ref_load(const uint8_t* m, int off, int n) {
    uint32_t v = 0;
    for (int i = n - 1; i >= 0; i--)
        v = v << 8 | m[off + i];
    return v;
}
static void ref_store(uint8_t* m, int off, uint32_t v, int n) {
    for (int i = 0; i < n; i++)
        m[off + i] = (uint8_t)(v >> 8 * i);
}

static void test_load_store(void) {
    static const uint8_t bytes[8]
        __attribute__((aligned(4))) = {0x81, 0x02, 0xf3, 0x74, 0x85, 0x96, 0x07, 0x18};
    const uint8_t* p = bytes;
    CHECKV("p.lb 1(p!)", GAP8_LB_POSTINC(p, 1), (int8_t)ref_load(bytes, 0, 1));
    CHECKV("p.lbu 2(p!)", GAP8_LBU_POSTINC(p, 2), ref_load(bytes, 1, 1));
    CHECKV("p.lh -1(p!) (misaligned)", GAP8_LH_POSTINC(p, -1), (int16_t)ref_load(bytes, 3, 2));
    CHECKV("p.lhu 3(p!)", GAP8_LHU_POSTINC(p, 3), ref_load(bytes, 2, 2));
    CHECKV("  pointer after +1 +2 -1 +3", p - bytes, 5);
    const uint8_t* q = bytes;
    CHECKV("p.lw 4(q!)", GAP8_LW_POSTINC(q, 4), ref_load(bytes, 0, 4));
    CHECKV("p.lw rs2(q!) (rs2 = -4)", GAP8_LW_POSTINC_R(q, -4), ref_load(bytes, 4, 4));
    CHECKV("p.lbu rs2(q!) (rs2 = 6)", GAP8_LBU_POSTINC_R(q, 6), ref_load(bytes, 0, 1));
    CHECKV("p.lh rs2(q!) (rs2 = 0)", GAP8_LH_POSTINC_R(q, 0), (int16_t)ref_load(bytes, 6, 2));
    CHECKV("  pointer after +4 -4 +6 +0", q - bytes, 6);
    CHECKV("p.lb rs2(q!) (rs2 = -6)", GAP8_LB_POSTINC_R(q, -6), (int8_t)ref_load(bytes, 6, 1));
    CHECKV("p.lhu rs2(q!) (rs2 = 1)", GAP8_LHU_POSTINC_R(q, 1), ref_load(bytes, 0, 2));
    CHECKV("p.lw rs2(rs1) (base + 4)", gap8_lw_rr(bytes, 4), ref_load(bytes, 4, 4));
    CHECKV("p.lb rs2(rs1) (base + 4)", gap8_lb_rr(bytes, 4), (int8_t)ref_load(bytes, 4, 1));
    CHECKV("p.lbu rs2(rs1) (base + 5)", gap8_lbu_rr(bytes, 5), ref_load(bytes, 5, 1));
    CHECKV("p.lh rs2(rs1) (base + 4)", gap8_lh_rr(bytes, 4), (int16_t)ref_load(bytes, 4, 2));
    CHECKV("p.lhu rs2(rs1) (base + 6)", gap8_lhu_rr(bytes, 6), ref_load(bytes, 6, 2));

    /* The same stores into out (Xpulp) and ref (plain C), then word by word. */
    uint32_t out[3] = {0, 0, 0};
    uint8_t ref[12] = {0};
    uint8_t* w = (uint8_t*)out;
    GAP8_SW_POSTINC(w, 0xdeadbeef, 4);
    ref_store(ref, 0, 0xdeadbeef, 4);
    GAP8_SH_POSTINC(w, 0x12345678, 2);
    ref_store(ref, 4, 0x5678, 2);
    GAP8_SB_POSTINC(w, 0xab, 1);
    ref_store(ref, 6, 0xab, 1);
    GAP8_SB_POSTINC_R(w, 0x1cd, 1);
    ref_store(ref, 7, 0xcd, 1);
    GAP8_SH_POSTINC_R(w, 0x9999, -2);
    ref_store(ref, 8, 0x9999, 2);
    CHECKV("  pointer after +4 +2 +1 +1 -2", w - (uint8_t*)out, 6);
    GAP8_SW_POSTINC_R(w, 0x01020304, 6); /* misaligned */
    ref_store(ref, 6, 0x01020304, 4);
    CHECKV("  pointer after +6", w - (uint8_t*)out, 12);
    gap8_sb_rr(out, 8, 0x55);
    ref_store(ref, 8, 0x55, 1);
    gap8_sh_rr(out, 10, 0x7766);
    ref_store(ref, 10, 0x7766, 2);
    gap8_sw_rr(out, 0, 0x11223344);
    ref_store(ref, 0, 0x11223344, 4);
    CHECKV("stores: word 0 (sw imm, sw rr)", out[0], ref_load(ref, 0, 4));
    CHECKV("stores: word 1 (sh, sb, sw reg)", out[1], ref_load(ref, 4, 4));
    CHECKV("stores: word 2 (sh reg, sb/sh rr)", out[2], ref_load(ref, 8, 4));
}

int main(void) {
    test_scalar();
    test_bits();
    test_simd();
    test_dot();
    test_pack();
    test_kernels_and_hwloops();
    test_load_store();
    printf("%d failures\n", failures);
    return failures;
}
