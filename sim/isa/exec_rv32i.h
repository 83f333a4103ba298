#pragma once
// RV32I semantics (also used by the compressed forms, which decode to the same operands).
#include "sim/isa/exec_common.h"

namespace gap8::exec {

GAP8_EXEC(lui) {
    h.x[d.rd] = d.imm;
    return next(d, pc);
}
GAP8_EXEC(auipc) {
    h.x[d.rd] = pc + d.imm;
    return next(d, pc);
}
GAP8_EXEC(jal) {
    h.x[d.rd] = pc + d.length;
    return pc + d.imm;
}
GAP8_EXEC(jalr) {
    uint32_t target = (h.x[d.rs1] + d.imm) & ~1u;
    h.x[d.rd] = pc + d.length;
    return target;
}

// A branch reports whether it was taken: RI5CY pays the taken penalty even when the
// target is the next instruction, so the core cannot tell from the next pc alone.
inline uint32_t branch(Hart& h, const Decoded& d, uint32_t pc, bool taken) {
    h.branch_taken = taken;
    return taken ? pc + d.imm : next(d, pc);
}
GAP8_EXEC(beq) { return branch(h, d, pc, h.x[d.rs1] == h.x[d.rs2]); }
GAP8_EXEC(bne) { return branch(h, d, pc, h.x[d.rs1] != h.x[d.rs2]); }
GAP8_EXEC(blt) { return branch(h, d, pc, s(h.x[d.rs1]) < s(h.x[d.rs2])); }
GAP8_EXEC(bge) { return branch(h, d, pc, s(h.x[d.rs1]) >= s(h.x[d.rs2])); }
GAP8_EXEC(bltu) { return branch(h, d, pc, h.x[d.rs1] < h.x[d.rs2]); }
GAP8_EXEC(bgeu) { return branch(h, d, pc, h.x[d.rs1] >= h.x[d.rs2]); }

// Loads and stores: the access to an untimed RAM inline (Bus::try_load), anything else through a call
// made last (a tail call), so that the common case needs no saved registers (callgrind on int_bench: lw
// went from 48 to 31 host instructions, sw from 59 to 44).
template <typename T, typename Ext>
[[gnu::noinline]] uint32_t load_rest(Hart& h, const Decoded& d, uint32_t pc, uint32_t addr) {
    h.x[d.rd] = uint32_t(Ext(static_cast<T>(h.bus->load<T>(addr))));
    return next(d, pc);
}
template <typename T, typename Ext>
inline uint32_t load_base_imm(Hart& h, const Decoded& d, uint32_t pc) {
    const uint32_t addr = h.x[d.rs1] + d.imm;
    uint32_t v;
    if (h.bus->try_load<T>(addr, v)) [[likely]] {
        h.x[d.rd] = uint32_t(Ext(static_cast<T>(v)));
        return next(d, pc);
    }
    return load_rest<T, Ext>(h, d, pc, addr);
}
template <typename T>
[[gnu::noinline]] uint32_t store_rest(Hart& h, const Decoded& d, uint32_t pc, uint32_t addr) {
    h.bus->store<T>(addr, h.x[d.rs2]);
    return next(d, pc);
}
template <typename T>
inline uint32_t store_base_imm(Hart& h, const Decoded& d, uint32_t pc) {
    const uint32_t addr = h.x[d.rs1] + d.imm;
    if (h.bus->try_store<T>(addr, h.x[d.rs2])) [[likely]]
        return next(d, pc);
    return store_rest<T>(h, d, pc, addr);
}
GAP8_EXEC(lb) { return load_base_imm<uint8_t, int8_t>(h, d, pc); }
GAP8_EXEC(lh) { return load_base_imm<uint16_t, int16_t>(h, d, pc); }
GAP8_EXEC(lw) { return load_base_imm<uint32_t, uint32_t>(h, d, pc); }
GAP8_EXEC(lbu) { return load_base_imm<uint8_t, uint8_t>(h, d, pc); }
GAP8_EXEC(lhu) { return load_base_imm<uint16_t, uint16_t>(h, d, pc); }
GAP8_EXEC(sb) { return store_base_imm<uint8_t>(h, d, pc); }
GAP8_EXEC(sh) { return store_base_imm<uint16_t>(h, d, pc); }
GAP8_EXEC(sw) { return store_base_imm<uint32_t>(h, d, pc); }

GAP8_EXEC(addi) {
    h.x[d.rd] = h.x[d.rs1] + d.imm;
    return next(d, pc);
}
GAP8_EXEC(slti) {
    h.x[d.rd] = s(h.x[d.rs1]) < d.imm;
    return next(d, pc);
}
GAP8_EXEC(sltiu) {
    h.x[d.rd] = h.x[d.rs1] < uint32_t(d.imm);
    return next(d, pc);
}
GAP8_EXEC(xori) {
    h.x[d.rd] = h.x[d.rs1] ^ d.imm;
    return next(d, pc);
}
GAP8_EXEC(ori) {
    h.x[d.rd] = h.x[d.rs1] | d.imm;
    return next(d, pc);
}
GAP8_EXEC(andi) {
    h.x[d.rd] = h.x[d.rs1] & d.imm;
    return next(d, pc);
}
GAP8_EXEC(slli) {
    h.x[d.rd] = h.x[d.rs1] << d.imm;
    return next(d, pc);
}
GAP8_EXEC(srli) {
    h.x[d.rd] = h.x[d.rs1] >> d.imm;
    return next(d, pc);
}
GAP8_EXEC(srai) {
    h.x[d.rd] = uint32_t(s(h.x[d.rs1]) >> d.imm);
    return next(d, pc);
}

GAP8_EXEC(add) {
    h.x[d.rd] = h.x[d.rs1] + h.x[d.rs2];
    return next(d, pc);
}
GAP8_EXEC(sub) {
    h.x[d.rd] = h.x[d.rs1] - h.x[d.rs2];
    return next(d, pc);
}
GAP8_EXEC(sll) {
    h.x[d.rd] = h.x[d.rs1] << (h.x[d.rs2] & 31);
    return next(d, pc);
}
GAP8_EXEC(slt) {
    h.x[d.rd] = s(h.x[d.rs1]) < s(h.x[d.rs2]);
    return next(d, pc);
}
GAP8_EXEC(sltu) {
    h.x[d.rd] = h.x[d.rs1] < h.x[d.rs2];
    return next(d, pc);
}
GAP8_EXEC(xor_) {
    h.x[d.rd] = h.x[d.rs1] ^ h.x[d.rs2];
    return next(d, pc);
}
GAP8_EXEC(srl) {
    h.x[d.rd] = h.x[d.rs1] >> (h.x[d.rs2] & 31);
    return next(d, pc);
}
GAP8_EXEC(sra) {
    h.x[d.rd] = uint32_t(s(h.x[d.rs1]) >> (h.x[d.rs2] & 31));
    return next(d, pc);
}
GAP8_EXEC(or_) {
    h.x[d.rd] = h.x[d.rs1] | h.x[d.rs2];
    return next(d, pc);
}
GAP8_EXEC(and_) {
    h.x[d.rd] = h.x[d.rs1] & h.x[d.rs2];
    return next(d, pc);
}

// fence orders memory; every access here completes in order, so it is a no-op.
// fence.i: stores already invalidate the decoded instructions they overwrite.
GAP8_EXEC(fence) { return next(d, pc); }
GAP8_EXEC(fence_i) { return next(d, pc); }
GAP8_EXEC(ecall) { throw Trap{TrapCause::EcallM, 0}; }
GAP8_EXEC(ebreak) { throw Trap{TrapCause::Breakpoint, pc}; }
GAP8_EXEC(mret) { return leave_trap(h); }
// No interrupt source is modelled on the FC yet, so wfi retires as a no-op (allowed by the spec).
GAP8_EXEC(wfi) { return next(d, pc); }
GAP8_EXEC(illegal) { throw Trap{TrapCause::IllegalInstruction, d.bits}; }

} // namespace gap8::exec
