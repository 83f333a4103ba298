#include "sim/isa/disasm.h"

#include <fmt/format.h>

#include "sim/core/csr_state.h"
#include "sim/isa/decoder.h"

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
    }
    return std::string(s->name);
}

std::string disassemble(uint32_t bits, uint32_t pc) { return disassemble(decode(bits), pc); }

} // namespace gap8
