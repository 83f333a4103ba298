/* The assembler hardware-loop macros of <gap8/hwloop.h>, once each, under a symbol enc_<name>
 * (checked by xpulp_encodings.cmake against xpulp_encodings.txt). RVC is off so that every nop
 * is 4 bytes and the offsets below are easy to count: each comment gives the expected field. */
#include <gap8/hwloop.h>

    .option norvc
    .text

.macro ENC name
    .globl enc_\name
    .type enc_\name, @function
enc_\name:
.endm

ENC lp_setup              /* L 0, rs1 = a3 (13), last at +12: uimm 6 */
    GAP8_LP_SETUP 0, a3, 1f
    nop
    nop
1:  nop

ENC lp_setup_x7           /* L 1, rs1 = x7, last at +4: uimm 2 */
    GAP8_LP_SETUP 1, x7, 1f
1:  nop

ENC lp_setup_fp           /* rs1 = fp (8) */
    GAP8_LP_SETUP 0, fp, 1f
1:  nop

ENC lp_setup_s11          /* rs1 = s11 (27) */
    GAP8_LP_SETUP 0, s11, 1f
1:  nop

ENC lp_setup_t6           /* rs1 = t6 (31) */
    GAP8_LP_SETUP 0, t6, 1f
1:  nop

ENC lp_setupi             /* L 1, count 4095, last at +8: uimmS 4 */
    GAP8_LP_SETUPI 1, 4095, 1f
    nop
1:  nop

ENC lp_starti             /* L 1, start at +16: uimm 8 */
    GAP8_LP_STARTI 1, 1f
    nop
    nop
    nop
1:  nop

ENC lp_endi               /* L 0, last at +20: uimm 10 */
    GAP8_LP_ENDI 0, 1f
    nop
    nop
    nop
    nop
1:  nop

ENC lp_count              /* L 1, rs1 = a5 (15) */
    GAP8_LP_COUNT 1, a5

ENC lp_counti             /* L 0, count 2500 (above 2047: the field is unsigned) */
    GAP8_LP_COUNTI 0, 2500

ENC hwloop_begin          /* L 0, rs1 = t1 (6), 3-instruction body: uimm 6 */
    GAP8_HWLOOP_BEGIN 0, t1
    addi a0, a0, 1
    addi a0, a0, 2
    addi a0, a0, 3
    GAP8_HWLOOP_END 0
    ret

ENC hwloopi_begin         /* L 1, count 7, 1-instruction body: uimmS 2 */
    GAP8_HWLOOPI_BEGIN 1, 7
    addi a0, a0, 1
    GAP8_HWLOOP_END 1
    ret

ENC hwloop_outer          /* L 1, rs1 = a0; its last instruction is at +20: uimm 10 */
    GAP8_HWLOOP_BEGIN 1, a0
    addi a2, a2, 1
ENC hwloop_inner          /* L 0, rs1 = a1; last at +8 from this lp.setup: uimm 4 */
    GAP8_HWLOOP_BEGIN 0, a1
    addi a3, a3, 1
    addi a3, a3, 1
    GAP8_HWLOOP_END 0
    addi a2, a2, 1
    GAP8_HWLOOP_END 1
    ret
