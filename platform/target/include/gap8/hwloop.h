/* GAP8 hardware loops (lp.* of xpulpv2.md B4, semantics gap8.md B2), for assembly and for inline asm.
 *
 * clang cannot generate hardware loops and its assembler does not know lp.*, so this header defines
 * assembler macros that emit the GAP8 encodings (opcode 0x7b, funct3 = the operation, L = bit 7):
 *
 *   GAP8_LP_SETUP   L, rs1, last    lp.setup  L, rs1, last: count = rs1, start = the next instruction,
 *                                   end = last, the address of the LAST instruction of the body
 *                                   (inclusive, gap8.md B2); last - . in 4..8190
 *   GAP8_LP_SETUPI  L, count, last  lp.setupi: count = 0..4095, last - . in 4..62
 *   GAP8_LP_STARTI  L, start        lp.starti: start = the label start (start - . in 0..8190)
 *   GAP8_LP_ENDI    L, last         lp.endi:   end = the label last, inclusive (last - . in 0..8190)
 *   GAP8_LP_COUNT   L, rs1          lp.count:  count = rs1
 *   GAP8_LP_COUNTI  L, count        lp.counti: count = 0..4095
 *
 *   GAP8_HWLOOP_BEGIN  L, rs1   ... body ... GAP8_HWLOOP_END L   (lp.setup; body up to 2047 words)
 *   GAP8_HWLOOPI_BEGIN L, count ... body ... GAP8_HWLOOP_END L   (lp.setupi; body up to 15 words)
 *     run body count times (count >= 1: a hardware loop always runs its body at least once). BEGIN
 *     aligns the setup instruction to 4 bytes (CV32E40P needs word-aligned loop start and end; GAP8's
 *     rule is not documented) and turns RVC off inside the body, so that the last instruction is the
 *     4 bytes before the END. The macros use the numeric local labels 4742, 47400 and 47401: do not
 *     use those yourself.
 *
 * L is 0 or 1; with nested loops the inner one is loop 0. Bodies should keep to 32-bit instructions
 * (the BEGIN/END pair sees to that), not branch out of the loop, and have no alignment directives.
 * An offset out of range fails the assembly with "invalid .org offset" (see GAP8_LP_RANGE_).
 *
 * How: the offset fields (end - pc) >> 1 are differences of labels, which .insn cannot take as a
 * forward reference, so the macros write the instruction with .word, and GAP8_ASM_REGNUM turns a
 * register name into its number for the rs1 field. The assembler resolves the label differences
 * only without linker relaxation: build with -mno-relax (cmake/TargetProgram.cmake does).
 *
 * In C, the same macros are defined for inline asm (a top-level asm statement in each translation
 * unit that includes this header), and GAP8_HWLOOP_ASM / GAP8_HWLOOPI_ASM wrap an asm body:
 *
 *     // sum of n >= 1 words at p
 *     int32_t sum = 0, tmp;
 *     __asm__ volatile(GAP8_HWLOOP_ASM(0, "%[n]",
 *                                      "lw   %[t], 0(%[p])\n\t"
 *                                      "addi %[p], %[p], 4\n\t"
 *                                      "add  %[s], %[s], %[t]")
 *                      : [s] "+r"(sum), [p] "+r"(p), [t] "=&r"(tmp)
 *                      : [n] "r"(n)
 *                      : "memory");
 *
 * The body is asm text: Xpulp instructions go in as .insn lines (see <gap8/xpulp.h> for encodings).
 */
#ifndef GAP8_HWLOOP_H
#define GAP8_HWLOOP_H

/* clang-format off */
#ifdef __ASSEMBLER__

/* \sym = the number of the integer register \reg (x0..x31 or an ABI name). */
.macro GAP8_ASM_REGNUM sym, reg
    .set \sym, -1
    .irp n, 0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31
        .ifc \reg, x\n
            .set \sym, \n
        .endif
    .endr
    .set .Lgap8_regnum_i, 0
    .irp r, zero,ra,sp,gp,tp,t0,t1,t2,s0,s1,a0,a1,a2,a3,a4,a5,a6,a7
        .ifc \reg, \r
            .set \sym, .Lgap8_regnum_i
        .endif
        .set .Lgap8_regnum_i, .Lgap8_regnum_i + 1
    .endr
    .irp r, s2,s3,s4,s5,s6,s7,s8,s9,s10,s11,t3,t4,t5,t6
        .ifc \reg, \r
            .set \sym, .Lgap8_regnum_i
        .endif
        .set .Lgap8_regnum_i, .Lgap8_regnum_i + 1
    .endr
    .ifc \reg, fp
        .set \sym, 8
    .endif
    .if \sym < 0
        .error "GAP8_ASM_REGNUM: not an integer register"
    .endif
.endm

.macro GAP8_LP_CHECK_ L, count
    .if (\L != 0) && (\L != 1)
        .error "hardware loop: L must be 0 or 1"
    .endif
    .if ((\count) < 0) || ((\count) > 4095)
        .error "hardware loop: count must be 0..4095"
    .endif
.endm

/* Fails the assembly with "invalid .org offset" unless lo <= target - . <= hi. A forward label is
 * only known at layout time, where .org is the one check the assembler makes; the .org sits in a
 * section of its own (empty, dropped by --gc-sections), as in the code it would depend on itself. */
.macro GAP8_LP_RANGE_ target, lo, hi
4742:
    .pushsection .text.gap8_hwloop_check, "ax", @progbits
    .org . - ((((\target) - 4742b < (\lo)) | ((\target) - 4742b > (\hi))) & 1)
    .popsection
.endm

.macro GAP8_LP_STARTI L, start
    GAP8_LP_CHECK_ \L, 0
    GAP8_LP_RANGE_ \start, 0, 8190
    .word 0x007b | (\L << 7) | (((((\start) - .) >> 1) & 0xfff) << 20)
.endm

.macro GAP8_LP_ENDI L, last
    GAP8_LP_CHECK_ \L, 0
    GAP8_LP_RANGE_ \last, 0, 8190
    .word 0x107b | (\L << 7) | (((((\last) - .) >> 1) & 0xfff) << 20)
.endm

.macro GAP8_LP_COUNT L, rs1
    GAP8_LP_CHECK_ \L, 0
    .insn i 0x7b, 2, x\L, \rs1, 0
.endm

.macro GAP8_LP_COUNTI L, count
    GAP8_LP_CHECK_ \L, \count
    .word 0x307b | (\L << 7) | ((\count) << 20)
.endm

.macro GAP8_LP_SETUP L, rs1, last
    GAP8_LP_CHECK_ \L, 0
    GAP8_ASM_REGNUM .Lgap8_lp_rs1, \rs1
    GAP8_LP_RANGE_ \last, 4, 8190
    .word 0x407b | (\L << 7) | (.Lgap8_lp_rs1 << 15) | (((((\last) - .) >> 1) & 0xfff) << 20)
.endm

.macro GAP8_LP_SETUPI L, count, last
    GAP8_LP_CHECK_ \L, \count
    GAP8_LP_RANGE_ \last, 4, 62
    .word 0x507b | (\L << 7) | (((((\last) - .) >> 1) & 0x1f) << 15) | ((\count) << 20)
.endm

.macro GAP8_HWLOOP_BEGIN L, rs1
    .balign 4
    .option push
    .option norvc
    GAP8_LP_SETUP \L, \rs1, (4740\L\()f - 4)
.endm

.macro GAP8_HWLOOPI_BEGIN L, count
    .balign 4
    .option push
    .option norvc
    GAP8_LP_SETUPI \L, \count, (4740\L\()f - 4)
.endm

.macro GAP8_HWLOOP_END L
4740\L\():
    .option pop
.endm

#else /* C: the same macros, for inline asm. Keep the two copies equal (the encoding test runs both). */

__asm__(".macro GAP8_ASM_REGNUM sym, reg\n"
        "    .set \\sym, -1\n"
        "    .irp n, 0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31\n"
        "        .ifc \\reg, x\\n\n"
        "            .set \\sym, \\n\n"
        "        .endif\n"
        "    .endr\n"
        "    .set .Lgap8_regnum_i, 0\n"
        "    .irp r, zero,ra,sp,gp,tp,t0,t1,t2,s0,s1,a0,a1,a2,a3,a4,a5,a6,a7\n"
        "        .ifc \\reg, \\r\n"
        "            .set \\sym, .Lgap8_regnum_i\n"
        "        .endif\n"
        "        .set .Lgap8_regnum_i, .Lgap8_regnum_i + 1\n"
        "    .endr\n"
        "    .irp r, s2,s3,s4,s5,s6,s7,s8,s9,s10,s11,t3,t4,t5,t6\n"
        "        .ifc \\reg, \\r\n"
        "            .set \\sym, .Lgap8_regnum_i\n"
        "        .endif\n"
        "        .set .Lgap8_regnum_i, .Lgap8_regnum_i + 1\n"
        "    .endr\n"
        "    .ifc \\reg, fp\n"
        "        .set \\sym, 8\n"
        "    .endif\n"
        "    .if \\sym < 0\n"
        "        .error \"GAP8_ASM_REGNUM: not an integer register\"\n"
        "    .endif\n"
        ".endm\n"
        ".macro GAP8_LP_CHECK_ L, count\n"
        "    .if (\\L != 0) && (\\L != 1)\n"
        "        .error \"hardware loop: L must be 0 or 1\"\n"
        "    .endif\n"
        "    .if ((\\count) < 0) || ((\\count) > 4095)\n"
        "        .error \"hardware loop: count must be 0..4095\"\n"
        "    .endif\n"
        ".endm\n"
        ".macro GAP8_LP_RANGE_ target, lo, hi\n"
        "4742:\n"
        "    .pushsection .text.gap8_hwloop_check, \"ax\", @progbits\n"
        "    .org . - ((((\\target) - 4742b < (\\lo)) | ((\\target) - 4742b > (\\hi))) & 1)\n"
        "    .popsection\n"
        ".endm\n"
        ".macro GAP8_LP_STARTI L, start\n"
        "    GAP8_LP_CHECK_ \\L, 0\n"
        "    GAP8_LP_RANGE_ \\start, 0, 8190\n"
        "    .word 0x007b | (\\L << 7) | (((((\\start) - .) >> 1) & 0xfff) << 20)\n"
        ".endm\n"
        ".macro GAP8_LP_ENDI L, last\n"
        "    GAP8_LP_CHECK_ \\L, 0\n"
        "    GAP8_LP_RANGE_ \\last, 0, 8190\n"
        "    .word 0x107b | (\\L << 7) | (((((\\last) - .) >> 1) & 0xfff) << 20)\n"
        ".endm\n"
        ".macro GAP8_LP_COUNT L, rs1\n"
        "    GAP8_LP_CHECK_ \\L, 0\n"
        "    .insn i 0x7b, 2, x\\L, \\rs1, 0\n"
        ".endm\n"
        ".macro GAP8_LP_COUNTI L, count\n"
        "    GAP8_LP_CHECK_ \\L, \\count\n"
        "    .word 0x307b | (\\L << 7) | ((\\count) << 20)\n"
        ".endm\n"
        ".macro GAP8_LP_SETUP L, rs1, last\n"
        "    GAP8_LP_CHECK_ \\L, 0\n"
        "    GAP8_ASM_REGNUM .Lgap8_lp_rs1, \\rs1\n"
        "    GAP8_LP_RANGE_ \\last, 4, 8190\n"
        "    .word 0x407b | (\\L << 7) | (.Lgap8_lp_rs1 << 15) | (((((\\last) - .) >> 1) & 0xfff) << 20)\n"
        ".endm\n"
        ".macro GAP8_LP_SETUPI L, count, last\n"
        "    GAP8_LP_CHECK_ \\L, \\count\n"
        "    GAP8_LP_RANGE_ \\last, 4, 62\n"
        "    .word 0x507b | (\\L << 7) | (((((\\last) - .) >> 1) & 0x1f) << 15) | ((\\count) << 20)\n"
        ".endm\n"
        ".macro GAP8_HWLOOP_BEGIN L, rs1\n"
        "    .balign 4\n"
        "    .option push\n"
        "    .option norvc\n"
        "    GAP8_LP_SETUP \\L, \\rs1, (4740\\L\\()f - 4)\n"
        ".endm\n"
        ".macro GAP8_HWLOOPI_BEGIN L, count\n"
        "    .balign 4\n"
        "    .option push\n"
        "    .option norvc\n"
        "    GAP8_LP_SETUPI \\L, \\count, (4740\\L\\()f - 4)\n"
        ".endm\n"
        ".macro GAP8_HWLOOP_END L\n"
        "4740\\L\\():\n"
        "    .option pop\n"
        ".endm\n");
/* clang-format on */

#define GAP8_HWLOOP_STR_(x) #x
#define GAP8_HWLOOP_STR(x) GAP8_HWLOOP_STR_(x)

/* clang-format off */
/// Inline-asm text: body (asm text) repeated count times; count is an asm operand such as "%[n]"
/// (a register, >= 1), L is 0 or 1. lp.setup.
#define GAP8_HWLOOP_ASM(L, count, body)                                                                      \
    "GAP8_HWLOOP_BEGIN " GAP8_HWLOOP_STR(L) ", " count "\n\t"                                                \
    body "\n\t"                                                                                              \
    "GAP8_HWLOOP_END " GAP8_HWLOOP_STR(L) "\n\t"

/// Inline-asm text: body repeated count times, count a constant 1..4095, body at most 15 instructions.
/// lp.setupi.
#define GAP8_HWLOOPI_ASM(L, count, body)                                                                     \
    "GAP8_HWLOOPI_BEGIN " GAP8_HWLOOP_STR(L) ", " GAP8_HWLOOP_STR(count) "\n\t"                              \
    body "\n\t"                                                                                              \
    "GAP8_HWLOOP_END " GAP8_HWLOOP_STR(L) "\n\t"
/* clang-format on */

#endif /* __ASSEMBLER__ */
#endif
