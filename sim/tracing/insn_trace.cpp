#include "sim/tracing/insn_trace.h"

#include <fmt/format.h>

#include "sim/isa/decoder.h"
#include "sim/isa/disasm.h"

namespace gap8 {

InsnTrace::InsnTrace(std::FILE* out, const char* core_name, const loader::ElfImage* image,
                     const ClockDomain& domain)
    : out_(out), core_name_(core_name), image_(image), domain_(domain) {}

void InsnTrace::write_header(std::FILE* out) {
    fmt::print(out, "# time_ps core cycle pc insn disassembly [rd=value] [<symbol>]\n");
}

void InsnTrace::on_insn(const Hart& h, uint64_t start_cycle, uint32_t pc, const Decoded& d) {
    std::string text = disassemble(d, pc);
    std::string bits = d.length == 2 ? fmt::format("    {:04x}", d.bits) : fmt::format("{:08x}", d.bits);
    std::string write = d.rd ? fmt::format(" {}=0x{:08x}", reg_name(d.rd), h.x[d.rd]) : std::string();
    // A reg write is shown only for instructions that have a destination in the table layout.
    const InsnSpec* s = spec_of(d);
    if (s && (s->timing == TimingClass::Store || s->timing == TimingClass::Branch)) write.clear();
    std::string where;
    if (image_) {
        std::string sym = image_->describe(pc);
        if (!sym.empty() && sym.find('+') == std::string::npos) where = " <" + sym + ">";
    }
    fmt::print(out_, "{} {} {} 0x{:08x} {} {:<32}{}{}\n", domain_.time_of_cycle(start_cycle), core_name_,
               start_cycle, pc, bits, text, write, where);
}

} // namespace gap8
