#pragma once
// Disassembly from the instruction table, for traces and error messages.
#include <cstdint>
#include <string>

#include "sim/isa/decoded.h"

namespace gap8 {

/// ABI name of register x`index` ("zero", "ra", "sp", ...).
const char* reg_name(unsigned index);
/// Name of a CSR ("mstatus", "pccr3", ...) or its number in hex.
std::string csr_name(uint32_t number);

/// "addi a0, a0, 1"; branch and jump targets are absolute, computed from `pc`.
std::string disassemble(const Decoded& insn, uint32_t pc);
std::string disassemble(uint32_t bits, uint32_t pc);

} // namespace gap8
