#include "sim/isa/disasm.h"

#include <fmt/format.h>

#include "sim/isa/csr_state.h"
#include "sim/isa/decoder.h"
#include "sim/isa/exec_hwloop.h"
#include "sim/isa/exec_xpulp.h"

namespace gap8 {

namespace {

constexpr const char* kRegNames[32] = {"zero", "ra", "sp", "gp", "tp",  "t0",  "t1", "t2", "s0", "s1", "a0",
                                       "a1",   "a2", "a3", "a4", "a5",  "a6",  "a7", "s2", "s3", "s4", "s5",
                                       "s6",   "s7", "s8", "s9", "s10", "s11", "t3", "t4", "t5", "t6"};

struct CsrName {
    uint32_t number;
    const char* name;
};
constexpr CsrName kCsrNames[] = {
    {csr::kMstatus, "mstatus"},     {csr::kMisa, "misa"},         {csr::kMie, "mie"},
    {csr::kMtvec, "mtvec"},         {csr::kMscratch, "mscratch"}, {csr::kMepc, "mepc"},
    {csr::kMcause, "mcause"},       {csr::kMtval, "mtval"},       {csr::kMip, "mip"},
    {csr::kMcycle, "mcycle"},       {csr::kMinstret, "minstret"}, {csr::kMcycleh, "mcycleh"},
    {csr::kMinstreth, "minstreth"}, {csr::kCycle, "cycle"},       {csr::kInstret, "instret"},
    {csr::kCycleh, "cycleh"},       {csr::kInstreth, "instreth"}, {csr::kMvendorid, "mvendorid"},
    {csr::kMarchid, "marchid"},     {csr::kMimpid, "mimpid"},     {csr::kMhartid, "mhartid"},
    {csr::kPcer, "pcer"},           {csr::kPcmr, "pcmr"},         {csr::kPccrAll, "pccr31"},
};

} // namespace

const char* reg_name(unsigned index) { return index < 32 ? kRegNames[index] : "?"; }

std::string csr_name(uint32_t number) {
    for (const CsrName& c : kCsrNames)
        if (c.number == number) return c.name;
    if (number >= csr::kPccr0 && number < csr::kPccrAll) return fmt::format("pccr{}", number - csr::kPccr0);
    return fmt::format("0x{:03x}", number);
}

std::string disassemble(const Decoded& d, uint32_t pc) {
    const InsnSpec* s = spec_of(d);
    if (!s)
        return d.length == 2 ? fmt::format("<illegal 0x{:04x}>", d.bits)
                             : fmt::format("<illegal 0x{:08x}>", d.bits);
    const char *rd = reg_name(d.rd), *rs1 = reg_name(d.rs1), *rs2 = reg_name(d.rs2);
    uint32_t target = pc + static_cast<uint32_t>(d.imm);
    const unsigned loop = exec::loop_index(d);
    const uint32_t uimm = static_cast<uint32_t>(d.imm);
    switch (s->print) {
    case Print::RdRs1Rs2: return fmt::format("{} {}, {}, {}", s->name, rd, rs1, rs2);
    case Print::RdRs1Imm: return fmt::format("{} {}, {}, {}", s->name, rd, rs1, d.imm);
    case Print::RdImmRs1: return fmt::format("{} {}, {}({})", s->name, rd, d.imm, rs1);
    case Print::Rs2ImmRs1: return fmt::format("{} {}, {}({})", s->name, rs2, d.imm, rs1);
    case Print::Rs1Rs2Target: return fmt::format("{} {}, {}, 0x{:x}", s->name, rs1, rs2, target);
    case Print::RdUpper: return fmt::format("{} {}, 0x{:x}", s->name, rd, uint32_t(d.imm) >> 12);
    case Print::RdTarget: return fmt::format("{} {}, 0x{:x}", s->name, rd, target);
    case Print::RdCsrRs1: return fmt::format("{} {}, {}, {}", s->name, rd, csr_name(d.imm), rs1);
    case Print::RdCsrZimm: return fmt::format("{} {}, {}, {}", s->name, rd, csr_name(d.imm), d.rs1);
    case Print::None: return std::string(s->name);
    case Print::RdRs2: return fmt::format("{} {}, {}", s->name, rd, rs2);
    case Print::RdImm: return fmt::format("{} {}, {}", s->name, rd, d.imm);
    case Print::Rs1Target: return fmt::format("{} {}, 0x{:x}", s->name, rs1, target);
    case Print::Target: return fmt::format("{} 0x{:x}", s->name, target);
    case Print::Rs1: return fmt::format("{} {}", s->name, rs1);
    case Print::RdRs1: return fmt::format("{} {}, {}", s->name, rd, rs1);
    case Print::RdImmRs1Inc: return fmt::format("{} {}, {}({}!)", s->name, rd, d.imm, rs1);
    case Print::RdRs2Rs1Inc: return fmt::format("{} {}, {}({}!)", s->name, rd, rs2, rs1);
    case Print::RdRs2Rs1: return fmt::format("{} {}, {}({})", s->name, rd, rs2, rs1);
    case Print::Rs2ImmRs1Inc: return fmt::format("{} {}, {}({}!)", s->name, rs2, d.imm, rs1);
    case Print::Rs2Rs3Rs1Inc:
        return fmt::format("{} {}, {}({}!)", s->name, rs2, reg_name(unsigned(d.imm)), rs1);
    case Print::Rs2Rs3Rs1: return fmt::format("{} {}, {}({})", s->name, rs2, reg_name(unsigned(d.imm)), rs1);
    case Print::RdRs1Rs2Imm: return fmt::format("{} {}, {}, {}, {}", s->name, rd, rs1, rs2, d.imm);
    case Print::RdRs1SizeOff:
        return fmt::format("{} {}, {}, {}, {}", s->name, rd, rs1, d.imm >> 5, d.imm & 31);
    case Print::Rs1ImmTarget:
        return fmt::format("{} {}, {}, 0x{:x}", s->name, rs1, exec::branch_imm5(d.bits), target);
    // Hardware loops: the loop index as x0 / x1 and the offsets (in halfwords) as absolute addresses.
    case Print::LoopTarget: return fmt::format("{} x{}, 0x{:x}", s->name, loop, pc + exec::loop_offset(uimm));
    case Print::LoopImm: return fmt::format("{} x{}, {}", s->name, loop, uimm);
    case Print::LoopRs1: return fmt::format("{} x{}, {}", s->name, loop, rs1);
    case Print::LoopRs1Target:
        return fmt::format("{} x{}, {}, 0x{:x}", s->name, loop, rs1, pc + exec::loop_offset(uimm));
    case Print::LoopImmTarget:
        return fmt::format("{} x{}, {}, 0x{:x}", s->name, loop, uimm,
                           pc + exec::loop_offset(exec::setupi_end_halfwords(d.bits)));
    }
    return std::string(s->name);
}

std::string disassemble(uint32_t bits, uint32_t pc) { return disassemble(decode(bits), pc); }

} // namespace gap8
