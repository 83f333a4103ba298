#include "sim/isa/decoder.h"

#include <algorithm>
#include <bit>
#include <vector>

#include "sim/isa/exec_rv32i.h"

namespace gap8 {

namespace {

constexpr uint32_t field(uint32_t v, int hi, int lo) { return (v >> lo) & ((1u << (hi - lo + 1)) - 1); }
constexpr uint32_t bit(uint32_t v, int b) { return (v >> b) & 1; }
constexpr int32_t sext(uint32_t v, int width) {
    return static_cast<int32_t>(v << (32 - width)) >> (32 - width);
}
constexpr uint8_t creg(uint32_t v) { return static_cast<uint8_t>(8 + (v & 7)); } // rd'/rs1'/rs2'

void extract(Fmt fmt, uint32_t v, Decoded& d) {
    auto rd = [&] { return static_cast<uint8_t>(field(v, 11, 7)); };
    auto rs1 = [&] { return static_cast<uint8_t>(field(v, 19, 15)); };
    auto rs2 = [&] { return static_cast<uint8_t>(field(v, 24, 20)); };
    switch (fmt) {
    case Fmt::R: d.rd = rd(), d.rs1 = rs1(), d.rs2 = rs2(); break;
    case Fmt::I: d.rd = rd(), d.rs1 = rs1(), d.imm = sext(field(v, 31, 20), 12); break;
    case Fmt::IShift: d.rd = rd(), d.rs1 = rs1(), d.imm = int32_t(field(v, 24, 20)); break;
    case Fmt::S:
        d.rs1 = rs1(), d.rs2 = rs2();
        d.imm = sext(field(v, 31, 25) << 5 | field(v, 11, 7), 12);
        break;
    case Fmt::B:
        d.rs1 = rs1(), d.rs2 = rs2();
        d.imm = sext(bit(v, 31) << 12 | bit(v, 7) << 11 | field(v, 30, 25) << 5 | field(v, 11, 8) << 1, 13);
        break;
    case Fmt::U: d.rd = rd(), d.imm = int32_t(v & 0xFFFFF000u); break;
    case Fmt::J:
        d.rd = rd();
        d.imm =
            sext(bit(v, 31) << 20 | field(v, 19, 12) << 12 | bit(v, 20) << 11 | field(v, 30, 21) << 1, 21);
        break;
    case Fmt::Csr: d.rd = rd(), d.rs1 = rs1(), d.imm = int32_t(field(v, 31, 20)); break;
    case Fmt::CsrImm: d.rd = rd(), d.rs1 = rs1() /* zimm */, d.imm = int32_t(field(v, 31, 20)); break;
    case Fmt::None: break;

    case Fmt::CAddi4spn:
        d.rd = creg(field(v, 4, 2)), d.rs1 = 2;
        d.imm = int32_t(field(v, 12, 11) << 4 | field(v, 10, 7) << 6 | bit(v, 6) << 2 | bit(v, 5) << 3);
        break;
    case Fmt::CLw:
        d.rd = creg(field(v, 4, 2)), d.rs1 = creg(field(v, 9, 7));
        d.imm = int32_t(field(v, 12, 10) << 3 | bit(v, 6) << 2 | bit(v, 5) << 6);
        break;
    case Fmt::CSw:
        d.rs2 = creg(field(v, 4, 2)), d.rs1 = creg(field(v, 9, 7));
        d.imm = int32_t(field(v, 12, 10) << 3 | bit(v, 6) << 2 | bit(v, 5) << 6);
        break;
    case Fmt::CAddi: d.rd = d.rs1 = rd(), d.imm = sext(bit(v, 12) << 5 | field(v, 6, 2), 6); break;
    case Fmt::CJal:
    case Fmt::CJ:
        d.rd = fmt == Fmt::CJal ? 1 : 0;
        d.imm = sext(bit(v, 12) << 11 | bit(v, 11) << 4 | field(v, 10, 9) << 8 | bit(v, 8) << 10 |
                         bit(v, 7) << 6 | bit(v, 6) << 7 | field(v, 5, 3) << 1 | bit(v, 2) << 5,
                     12);
        break;
    case Fmt::CLi: d.rd = rd(), d.rs1 = 0, d.imm = sext(bit(v, 12) << 5 | field(v, 6, 2), 6); break;
    case Fmt::CAddi16sp:
        d.rd = d.rs1 = 2;
        d.imm = sext(bit(v, 12) << 9 | bit(v, 6) << 4 | bit(v, 5) << 6 | field(v, 4, 3) << 7 | bit(v, 2) << 5,
                     10);
        break;
    case Fmt::CLui: d.rd = rd(), d.imm = sext(bit(v, 12) << 17 | field(v, 6, 2) << 12, 18); break;
    case Fmt::CShift: d.rd = d.rs1 = creg(field(v, 9, 7)), d.imm = int32_t(field(v, 6, 2)); break;
    case Fmt::CAndi:
        d.rd = d.rs1 = creg(field(v, 9, 7)), d.imm = sext(bit(v, 12) << 5 | field(v, 6, 2), 6);
        break;
    case Fmt::CArith: d.rd = d.rs1 = creg(field(v, 9, 7)), d.rs2 = creg(field(v, 4, 2)); break;
    case Fmt::CBranch:
        d.rs1 = creg(field(v, 9, 7)), d.rs2 = 0;
        d.imm = sext(bit(v, 12) << 8 | field(v, 11, 10) << 3 | field(v, 6, 5) << 6 | field(v, 4, 3) << 1 |
                         bit(v, 2) << 5,
                     9);
        break;
    case Fmt::CSlli: d.rd = d.rs1 = rd(), d.imm = int32_t(field(v, 6, 2)); break;
    case Fmt::CLwsp:
        d.rd = rd(), d.rs1 = 2;
        d.imm = int32_t(bit(v, 12) << 5 | field(v, 6, 4) << 2 | field(v, 3, 2) << 6);
        break;
    case Fmt::CJr: d.rd = 0, d.rs1 = rd(), d.imm = 0; break;
    case Fmt::CMv: d.rd = rd(), d.rs1 = 0, d.rs2 = static_cast<uint8_t>(field(v, 6, 2)); break;
    case Fmt::CJalr: d.rd = 1, d.rs1 = rd(), d.imm = 0; break;
    case Fmt::CAdd: d.rd = d.rs1 = rd(), d.rs2 = static_cast<uint8_t>(field(v, 6, 2)); break;
    case Fmt::CSwsp:
        d.rs2 = static_cast<uint8_t>(field(v, 6, 2)), d.rs1 = 2;
        d.imm = int32_t(field(v, 12, 9) << 2 | field(v, 8, 7) << 6);
        break;
    case Fmt::CNone: break;

    case Fmt::RAcc: d.rd = rd(), d.rs1 = rs1(), d.rs2 = rs2(); break;
    case Fmt::SimdImm:
    case Fmt::SimdImmAcc:
        d.rd = rd(), d.rs1 = rs1(), d.imm = sext(field(v, 24, 20) << 1 | bit(v, 25), 6);
        break;
    case Fmt::SimdImmU:
    case Fmt::SimdImmUAcc:
        d.rd = rd(), d.rs1 = rs1(), d.imm = int32_t(field(v, 24, 20) << 1 | bit(v, 25));
        break;
    case Fmt::BitField:
    case Fmt::BitFieldAcc: d.rd = rd(), d.rs1 = rs1(), d.imm = int32_t(field(v, 29, 20)); break;
    case Fmt::RShift:
    case Fmt::RShiftAcc: d.rd = rd(), d.rs1 = rs1(), d.rs2 = rs2(), d.imm = int32_t(field(v, 29, 25)); break;
    case Fmt::SReg: d.rs1 = rs1(), d.rs2 = rs2(), d.imm = int32_t(field(v, 11, 7)); break;
    case Fmt::BImm:
        d.rs1 = rs1();
        d.imm = sext(bit(v, 31) << 12 | bit(v, 7) << 11 | field(v, 30, 25) << 5 | field(v, 11, 8) << 1, 13);
        break;
    case Fmt::HwLoop: d.imm = int32_t(field(v, 31, 20)); break;
    case Fmt::HwLoopRs1: d.rs1 = rs1(), d.imm = int32_t(field(v, 31, 20)); break;
    }
}

/// Registers read besides rs1 and rs2: rd for the accumulating formats, rs3 for register-offset stores.
uint32_t extra_reads(Fmt fmt, const Decoded& d) {
    switch (fmt) {
    case Fmt::RAcc:
    case Fmt::SimdImmAcc:
    case Fmt::SimdImmUAcc:
    case Fmt::BitFieldAcc:
    case Fmt::RShiftAcc: return 1u << d.rd;
    case Fmt::SReg: return 1u << d.imm;
    default: return 0;
    }
}

bool constraints_hold(const InsnSpec& s, const Decoded& d) {
    if ((s.constraints & kRdNonZero) && d.rd == 0) return false;
    if ((s.constraints & kRs1NonZero) && d.rs1 == 0) return false;
    if ((s.constraints & kImmNonZero) && d.imm == 0) return false;
    return true;
}

/// Table indices, most specific mask first: where encodings nest (c.jr inside
/// c.mv, c.nop inside c.addi), the more specific entry wins.
const std::vector<uint16_t>& decode_order() {
    static const std::vector<uint16_t> order = [] {
        auto table = isa_table();
        std::vector<uint16_t> o(table.size());
        for (uint16_t i = 0; i < o.size(); ++i)
            o[i] = i;
        std::stable_sort(o.begin(), o.end(), [&](uint16_t a, uint16_t b) {
            return std::popcount(table[a].mask) > std::popcount(table[b].mask);
        });
        return o;
    }();
    return order;
}

} // namespace

Decoded decode(uint32_t bits) {
    Decoded d;
    d.length = static_cast<uint8_t>(insn_length(bits));
    if (d.length == 2) bits &= 0xFFFF;
    d.bits = bits;
    d.exec = exec::illegal;
    d.spec = kIllegalSpec;
    auto table = isa_table();
    for (uint16_t i : decode_order()) {
        const InsnSpec& s = table[i];
        if (s.compressed() != (d.length == 2) || !s.matches(bits)) continue;
        Decoded candidate = d;
        extract(s.fmt, bits, candidate);
        if (!constraints_hold(s, candidate)) return d; // a reserved encoding: illegal
        candidate.exec = s.exec;
        candidate.spec = i;
        candidate.timing = s.timing;
        candidate.power = s.power;
        uint32_t reads = (1u << candidate.rs1) | (1u << candidate.rs2);
        if (s.fmt == Fmt::CsrImm) reads = 1u << candidate.rs2; // rs1 holds zimm
        reads |= extra_reads(s.fmt, candidate);
        candidate.reads = reads & ~1u;
        return candidate;
    }
    return d;
}

const InsnSpec* spec_of(const Decoded& insn) {
    return insn.spec == kIllegalSpec ? nullptr : &isa_table()[insn.spec];
}

} // namespace gap8
