#include "sim/debug/registers.h"

#include <array>

#include <fmt/format.h>

namespace gap8::debug {

namespace {

constexpr std::array<const char*, 32> kGprNames = {
    "zero", "ra", "sp", "gp", "tp", "t0", "t1", "t2", "fp", "s1", "a0",  "a1",  "a2", "a3", "a4", "a5",
    "a6",   "a7", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "t3", "t4", "t5", "t6"};

// RI5CY's performance counters are PCCR0..30 at 0x780 + n (gap8.md F: the first 17 count the GAP8
// events); its hardware loops are the custom CSRs 0x7B0..0x7B6 (start, end, count of loops 0 and 1).
constexpr CsrRegister kCsrs[] = {
    {"mstatus", 0x300, "system"}, {"misa", 0x301, "system"},      {"mie", 0x304, "system"},
    {"mtvec", 0x305, "system"},   {"mscratch", 0x340, "system"},  {"mepc", 0x341, "system"},
    {"mcause", 0x342, "system"},  {"mtval", 0x343, "system"},     {"mip", 0x344, "system"},
    {"mhartid", 0xF14, "system"}, {"mcycle", 0xB00, "system"},    {"minstret", 0xB02, "system"},
    {"mcycleh", 0xB80, "system"}, {"minstreth", 0xB82, "system"}, {"lpstart0", 0x7B0, "system"},
    {"lpend0", 0x7B1, "system"},  {"lpcount0", 0x7B2, "system"},  {"lpstart1", 0x7B4, "system"},
    {"lpend1", 0x7B5, "system"},  {"lpcount1", 0x7B6, "system"},  {"pcer", 0x7A0, "system"},
    {"pcmr", 0x7A1, "system"},    {"pccr0", 0x780, "system"},     {"pccr1", 0x781, "system"},
    {"pccr2", 0x782, "system"},   {"pccr3", 0x783, "system"},     {"pccr4", 0x784, "system"},
    {"pccr5", 0x785, "system"},   {"pccr6", 0x786, "system"},     {"pccr7", 0x787, "system"},
    {"pccr8", 0x788, "system"},   {"pccr9", 0x789, "system"},     {"pccr10", 0x78A, "system"},
    {"pccr11", 0x78B, "system"},  {"pccr12", 0x78C, "system"},    {"pccr13", 0x78D, "system"},
    {"pccr14", 0x78E, "system"},  {"pccr15", 0x78F, "system"},    {"pccr16", 0x790, "system"},
};

std::string make_target_xml() {
    std::string x = "<?xml version=\"1.0\"?>\n<!DOCTYPE target SYSTEM \"gdb-target.dtd\">\n"
                    "<target version=\"1.0\">\n<architecture>riscv:rv32</architecture>\n"
                    "<feature name=\"org.gnu.gdb.riscv.cpu\">\n";
    for (uint32_t i = 0; i < 32; ++i) {
        const char* type = i == 1 ? "code_ptr" : (i == 2 || i == 8) ? "data_ptr" : "int";
        x += fmt::format("  <reg name=\"{}\" bitsize=\"32\" type=\"{}\" regnum=\"{}\"/>\n", kGprNames[i],
                         type, i);
    }
    x += fmt::format("  <reg name=\"pc\" bitsize=\"32\" type=\"code_ptr\" regnum=\"{}\"/>\n</feature>\n",
                     kPcRegister);
    x += "<feature name=\"org.gnu.gdb.riscv.csr\">\n";
    for (const CsrRegister& c : kCsrs)
        x += fmt::format("  <reg name=\"{}\" bitsize=\"32\" type=\"int\" regnum=\"{}\" group=\"{}\"/>\n",
                         c.name, kCsrRegisterBase + c.csr, c.group);
    return x + "</feature>\n</target>\n";
}

} // namespace

std::span<const CsrRegister> csr_registers() { return kCsrs; }

const CsrRegister* find_csr(uint32_t csr) {
    for (const CsrRegister& c : kCsrs)
        if (c.csr == csr) return &c;
    return nullptr;
}

const char* gpr_name(uint32_t i) { return i < 32 ? kGprNames[i] : "?"; }

const std::string& target_xml() {
    static const std::string xml = make_target_xml();
    return xml;
}

} // namespace gap8::debug
