// .symtab and its .strtab: names for addresses, for traces and trap reports.
#include "sim/loader/elf_parts.h"

#include <algorithm>
#include <fmt/format.h>
#include <span>
#include <string_view>

namespace gap8::loader {
namespace {

std::vector<Elf32_Shdr> read_section_headers(const FileBytes& file, const Elf32_Ehdr& header) {
    if (header.e_shoff == 0 || header.e_shnum == 0) return {};
    if (header.e_shentsize != sizeof(Elf32_Shdr))
        file.fail(fmt::format("section header entry size is {}, expected {}", header.e_shentsize,
                              sizeof(Elf32_Shdr)));
    file.require(header.e_shoff, uint64_t{header.e_shnum} * sizeof(Elf32_Shdr), "section header table");
    std::vector<Elf32_Shdr> sections;
    for (unsigned i = 0; i < header.e_shnum; ++i)
        sections.push_back(
            file.read<Elf32_Shdr>(header.e_shoff + uint64_t{i} * sizeof(Elf32_Shdr), "section header"));
    return sections;
}

std::string_view name_at(const FileBytes& file, std::span<const uint8_t> strtab, uint32_t offset,
                         unsigned symbol_index) {
    if (offset >= strtab.size())
        file.fail(fmt::format("symbol {}: name offset {} is outside the string table ({} bytes)",
                              symbol_index, offset, strtab.size()));
    const auto* begin = reinterpret_cast<const char*>(strtab.data()) + offset;
    const auto* end = std::find(begin, reinterpret_cast<const char*>(strtab.data()) + strtab.size(), '\0');
    if (end == reinterpret_cast<const char*>(strtab.data()) + strtab.size())
        file.fail(fmt::format("symbol {}: name at offset {} is not terminated inside the string table",
                              symbol_index, offset));
    return {begin, static_cast<size_t>(end - begin)};
}

bool is_code_section(const std::vector<Elf32_Shdr>& sections, uint16_t index) {
    return index < sections.size() && (sections[index].sh_flags & SHF_EXECINSTR) != 0;
}

// Only defined functions, objects and plain labels name addresses; section, file, TLS and undefined
// symbols do not. Assembler-local labels (".LBB0_1", kept in RISC-V files for linker relaxation) and
// mapping symbols ("$x", "$d") would only hide the function they sit in.
bool names_an_address(const Elf32_Sym& sym, std::string_view name) {
    const unsigned type = ELF32_ST_TYPE(sym.st_info);
    if (type != STT_FUNC && type != STT_OBJECT && type != STT_NOTYPE) return false;
    if (sym.st_shndx == SHN_UNDEF || name.empty()) return false;
    return name.front() != '$' && !name.starts_with(".L");
}

} // namespace

std::vector<Symbol> read_symbols(const FileBytes& file, const Elf32_Ehdr& header) {
    const auto sections = read_section_headers(file, header);
    const auto symtab = std::find_if(sections.begin(), sections.end(),
                                     [](const Elf32_Shdr& s) { return s.sh_type == SHT_SYMTAB; });
    if (symtab == sections.end()) return {};

    if (symtab->sh_entsize != sizeof(Elf32_Sym) || symtab->sh_size % sizeof(Elf32_Sym) != 0)
        file.fail(fmt::format("symbol table: entry size {} and size {} do not describe {}-byte entries",
                              symtab->sh_entsize, symtab->sh_size, sizeof(Elf32_Sym)));
    if (symtab->sh_link >= sections.size() || sections[symtab->sh_link].sh_type != SHT_STRTAB)
        file.fail(fmt::format("symbol table: linked section {} is not a string table", symtab->sh_link));
    const Elf32_Shdr& strtab_header = sections[symtab->sh_link];
    const auto symbols_bytes = file.span(symtab->sh_offset, symtab->sh_size, "symbol table");
    const auto strtab = file.span(strtab_header.sh_offset, strtab_header.sh_size, "string table");

    std::vector<Symbol> symbols;
    const unsigned count = symtab->sh_size / sizeof(Elf32_Sym);
    for (unsigned i = 1; i < count; ++i) { // entry 0 is the reserved null symbol
        Elf32_Sym sym;
        std::memcpy(&sym, symbols_bytes.data() + uint64_t{i} * sizeof(Elf32_Sym), sizeof(sym));
        if (sym.st_shndx >= sections.size() && sym.st_shndx < SHN_LORESERVE)
            file.fail(fmt::format("symbol {}: section index {} does not exist ({} sections)", i, sym.st_shndx,
                                  sections.size()));
        const std::string_view name = name_at(file, strtab, sym.st_name, i);
        if (!names_an_address(sym, name)) continue;
        const unsigned type = ELF32_ST_TYPE(sym.st_info);
        symbols.push_back(Symbol{
            .name = std::string(name),
            .value = sym.st_value,
            .size = sym.st_size,
            .is_function =
                type == STT_FUNC || (type == STT_NOTYPE && is_code_section(sections, sym.st_shndx)),
        });
    }
    // Ties: functions first, then by name, so that describe() and tests do not depend on file order.
    std::sort(symbols.begin(), symbols.end(), [](const Symbol& a, const Symbol& b) {
        if (a.value != b.value) return a.value < b.value;
        if (a.is_function != b.is_function) return a.is_function;
        return a.name < b.name;
    });
    return symbols;
}

} // namespace gap8::loader
