#pragma once
// Zicsr semantics. The CSR number is in imm; the immediate forms keep zimm in rs1.
// csrrw with rd = x0 does not read; csrrs/csrrc with rs1 = x0 (or zimm 0) do not write.
#include "sim/isa/exec_common.h"

namespace gap8::exec {

GAP8_EXEC(csrrw) {
    uint32_t value = h.x[d.rs1];
    uint32_t old = d.rd ? csr_read(h, d.imm, d.bits) : 0;
    csr_write(h, d.imm, value, d.bits);
    h.x[d.rd] = old;
    return next(d, pc);
}
GAP8_EXEC(csrrs) {
    uint32_t mask = h.x[d.rs1];
    uint32_t old = csr_read(h, d.imm, d.bits);
    if (d.rs1) csr_write(h, d.imm, old | mask, d.bits);
    h.x[d.rd] = old;
    return next(d, pc);
}
GAP8_EXEC(csrrc) {
    uint32_t mask = h.x[d.rs1];
    uint32_t old = csr_read(h, d.imm, d.bits);
    if (d.rs1) csr_write(h, d.imm, old & ~mask, d.bits);
    h.x[d.rd] = old;
    return next(d, pc);
}
GAP8_EXEC(csrrwi) {
    uint32_t old = d.rd ? csr_read(h, d.imm, d.bits) : 0;
    csr_write(h, d.imm, d.rs1, d.bits);
    h.x[d.rd] = old;
    return next(d, pc);
}
GAP8_EXEC(csrrsi) {
    uint32_t old = csr_read(h, d.imm, d.bits);
    if (d.rs1) csr_write(h, d.imm, old | d.rs1, d.bits);
    h.x[d.rd] = old;
    return next(d, pc);
}
GAP8_EXEC(csrrci) {
    uint32_t old = csr_read(h, d.imm, d.bits);
    if (d.rs1) csr_write(h, d.imm, old & ~uint32_t(d.rs1), d.bits);
    h.x[d.rd] = old;
    return next(d, pc);
}

} // namespace gap8::exec
