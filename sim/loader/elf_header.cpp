// The ELF file header: is this an ELF32 little-endian RISC-V executable?
#include "sim/loader/elf_parts.h"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <string_view>

namespace gap8::loader {
namespace {

struct MachineName {
    uint16_t number;
    std::string_view name;
};

// The machines someone is likely to hand us by mistake, so that the message says more than a number.
constexpr std::array<MachineName, 9> machine_names{{
    {EM_386, "x86"},
    {EM_68K, "m68k"},
    {EM_MIPS, "MIPS"},
    {EM_PPC, "PowerPC"},
    {EM_ARM, "ARM"},
    {EM_X86_64, "x86-64"},
    {EM_AARCH64, "AArch64"},
    {EM_RISCV, "RISC-V"},
    {0xa5 /* EM_8051 */, "8051"},
}};

std::string machine_label(uint16_t machine) {
    for (const auto& entry : machine_names)
        if (entry.number == machine) return fmt::format("{} ({})", machine, entry.name);
    return fmt::format("{}", machine);
}

std::string_view type_label(uint16_t type) {
    switch (type) {
    case ET_NONE: return "ET_NONE, no file type";
    case ET_REL: return "ET_REL, a relocatable object file: link it first";
    case ET_DYN:
        return "ET_DYN, a shared object or position-independent executable: link with -static -no-pie";
    case ET_CORE: return "ET_CORE, a core dump";
    default: return "unknown type";
    }
}

void check_magic(const FileBytes& file) {
    if (file.size() == 0) file.fail("not an ELF file: the file is empty");
    const uint8_t magic[SELFMAG] = {ELFMAG0, ELFMAG1, ELFMAG2, ELFMAG3};
    const uint64_t present = std::min<uint64_t>(file.size(), SELFMAG);
    std::string seen;
    for (uint64_t i = 0; i < present; ++i)
        seen += fmt::format("{}{:02x}", i ? " " : "", file.at(i));
    for (uint64_t i = 0; i < present; ++i)
        if (file.at(i) != magic[i])
            file.fail(fmt::format("not an ELF file: bad magic {}, expected 7f 45 4c 46", seen));
    if (present < SELFMAG)
        file.fail(fmt::format("not an ELF file: {} bytes, too short for the ELF magic", present));
}

void check_ident(const FileBytes& file) {
    file.require(0, EI_NIDENT, "ELF identification bytes");
    const uint8_t elf_class = file.at(EI_CLASS);
    if (elf_class == ELFCLASS64) file.fail("wrong class: ELF64 file, expected ELF32 (RV32)");
    if (elf_class != ELFCLASS32)
        file.fail(fmt::format("wrong class: EI_CLASS is {}, expected 1 (ELF32)", elf_class));
    const uint8_t data = file.at(EI_DATA);
    if (data == ELFDATA2MSB) file.fail("big-endian file, expected little-endian (ELFDATA2LSB)");
    if (data != ELFDATA2LSB)
        file.fail(fmt::format("unknown byte order: EI_DATA is {}, expected 1 (little-endian)", data));
    if (file.at(EI_VERSION) != EV_CURRENT)
        file.fail(fmt::format("unknown ELF version {} in EI_VERSION, expected 1", file.at(EI_VERSION)));
}

} // namespace

Elf32_Ehdr read_header(const FileBytes& file) {
    check_magic(file);
    check_ident(file);
    const auto header = file.read<Elf32_Ehdr>(0, "ELF header");
    if (header.e_machine != EM_RISCV)
        file.fail(fmt::format("wrong machine: e_machine is {}, expected {}", machine_label(header.e_machine),
                              machine_label(EM_RISCV)));
    if (header.e_type != ET_EXEC)
        file.fail(fmt::format("not an executable: e_type is {} ({}), expected {} (ET_EXEC)", header.e_type,
                              type_label(header.e_type), ET_EXEC));
    if (header.e_version != EV_CURRENT)
        file.fail(fmt::format("unknown ELF version {} in e_version, expected 1", header.e_version));
    return header;
}

} // namespace gap8::loader
