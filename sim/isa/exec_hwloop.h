#pragma once
// Xpulpv2 hardware-loop set-up (xpulpv2.md B4, gap8.md B2; as GVSoC's pulp_v2.hpp lp_*_exec).
// L (bit 7) picks loop 0 or 1; uimm12 = bits[31:20] is in d.imm. Offsets are in halfwords from
// the lp.* instruction itself. The jump back at the loop end is the core's (HwLoops::at_end).
#include "sim/isa/exec_common.h"

namespace gap8::exec {

inline unsigned loop_index(const Decoded& d) { return (d.bits >> 7) & 1; }
inline uint32_t loop_offset(uint32_t halfwords) { return halfwords << 1; }

GAP8_EXEC(lp_starti) {
    h.hwloop.start[loop_index(d)] = pc + loop_offset(uint32_t(d.imm));
    return next(d, pc);
}
GAP8_EXEC(lp_endi) {
    unsigned i = loop_index(d);
    h.hwloop.end[i] = pc + loop_offset(uint32_t(d.imm));
    h.hwloop.update(i);
    return next(d, pc);
}
GAP8_EXEC(lp_count) {
    unsigned i = loop_index(d);
    h.hwloop.count[i] = h.x[d.rs1];
    h.hwloop.update(i);
    return next(d, pc);
}
GAP8_EXEC(lp_counti) {
    unsigned i = loop_index(d);
    h.hwloop.count[i] = uint32_t(d.imm);
    h.hwloop.update(i);
    return next(d, pc);
}
inline uint32_t loop_setup(Hart& h, const Decoded& d, uint32_t pc, uint32_t count, uint32_t end_halfwords) {
    unsigned i = loop_index(d);
    h.hwloop.start[i] = pc + d.length;
    h.hwloop.end[i] = pc + loop_offset(end_halfwords);
    h.hwloop.count[i] = count;
    h.hwloop.update(i);
    return next(d, pc);
}
/// lp.setup L, rs1, uimm: count = rs1, the body runs from the next instruction to pc + 2 * uimm.
GAP8_EXEC(lp_setup) { return loop_setup(h, d, pc, h.x[d.rs1], uint32_t(d.imm)); }
/// lp.setupi L, uimmL, uimmS: count = uimmL (bits 31:20), end = pc + 2 * uimmS (bits 19:15).
inline uint32_t setupi_end_halfwords(uint32_t bits) { return (bits >> 15) & 31; }
GAP8_EXEC(lp_setupi) { return loop_setup(h, d, pc, uint32_t(d.imm), setupi_end_halfwords(d.bits)); }

} // namespace gap8::exec
