#pragma once
// The registers GDB sees on every core, as one table: the general registers and pc (the `g` packet), and
// the CSRs a GAP8 user reads (fetched one by one with `p`). Remote register numbers: x0..x31 are 0..31, pc
// is 32, a CSR is 65 + its number (GDB's own numbering for RISC-V CSRs).
#include <cstdint>
#include <span>
#include <string>

namespace gap8::debug {

inline constexpr uint32_t kPcRegister = 32;
inline constexpr uint32_t kGRegisters = 33; ///< x0..x31 and pc: what `g` and `G` carry
inline constexpr uint32_t kCsrRegisterBase = 65;

/// One CSR as the target description names it.
struct CsrRegister {
    const char* name;
    uint32_t csr;      ///< its CSR number
    const char* group; ///< GDB's register group ("system": `info registers system`)
};

/// Every CSR GDB may read: machine mode, the counters, RI5CY's performance counters and hardware loops.
std::span<const CsrRegister> csr_registers();
/// The row of CSR number `csr`, or nullptr.
const CsrRegister* find_csr(uint32_t csr);

/// The ABI name of x`i` ("zero", "ra", "sp", ...).
const char* gpr_name(uint32_t i);

/// The target description of `qXfer:features:read:target.xml`: riscv:rv32, the cpu and csr features.
const std::string& target_xml();

} // namespace gap8::debug
