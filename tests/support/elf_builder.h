#pragma once
// Builds ELF32 RISC-V executables byte by byte, so that every field is known: the loader's unit tests and
// the seed writer of its fuzz target use it. Header only, no test framework.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <elf.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace gap8::test::elf {

constexpr uint32_t text_addr = 0x1c000000;
constexpr uint32_t data_addr = 0x1c001000;
// Section indices in the images the builder writes.
constexpr uint16_t text_section = 1, data_section = 2, symtab_section = 3, strtab_section = 4;

struct TestSegment {
    Elf32_Phdr header{};
    std::vector<uint8_t> bytes;
};

struct TestSymbol {
    std::string name;
    uint32_t value = 0;
    uint32_t size = 0;
    unsigned type = STT_FUNC;
    uint16_t section = text_section;
    unsigned bind = STB_GLOBAL;
};

/// Where build() put things, for tests that corrupt one field.
struct Layout {
    uint32_t phoff = 0;
    std::vector<uint32_t> segment_offsets;
    uint32_t shoff = 0;
    size_t size = 0;
    uint32_t section_header(uint16_t index) const { return shoff + index * sizeof(Elf32_Shdr); }
};

template <class T>
void put(std::vector<uint8_t>& bytes, size_t offset, T value) {
    if (offset + sizeof(T) > bytes.size())
        throw std::logic_error("ElfBuilder: put() past the end of the image");
    std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

template <class T>
void append(std::vector<uint8_t>& bytes, const T& value) {
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
}

inline void align4(std::vector<uint8_t>& bytes) { bytes.resize((bytes.size() + 3) & ~size_t{3}, 0); }

/// Writes Ehdr, Phdrs, segment bytes, .symtab, .strtab and the section headers, in that order.
struct ElfBuilder {
    Elf32_Ehdr header{};
    std::vector<TestSegment> segments;
    std::vector<TestSymbol> symbols;
    bool with_sections = true;
    Layout layout;

    ElfBuilder() {
        std::memcpy(header.e_ident, ELFMAG, SELFMAG);
        header.e_ident[EI_CLASS] = ELFCLASS32;
        header.e_ident[EI_DATA] = ELFDATA2LSB;
        header.e_ident[EI_VERSION] = EV_CURRENT;
        header.e_type = ET_EXEC;
        header.e_machine = EM_RISCV;
        header.e_version = EV_CURRENT;
        header.e_entry = text_addr;
        header.e_ehsize = sizeof(Elf32_Ehdr);
        header.e_phentsize = sizeof(Elf32_Phdr);
        header.e_shentsize = sizeof(Elf32_Shdr);
    }

    void add_segment(uint32_t type, uint32_t paddr, std::vector<uint8_t> bytes, uint32_t mem_size) {
        TestSegment s;
        s.header.p_type = type;
        s.header.p_vaddr = s.header.p_paddr = paddr;
        s.header.p_filesz = static_cast<uint32_t>(bytes.size());
        s.header.p_memsz = mem_size;
        s.header.p_flags = PF_R;
        s.header.p_align = 4;
        s.bytes = std::move(bytes);
        segments.push_back(std::move(s));
    }

    std::vector<uint8_t> build() {
        layout = {};
        std::vector<uint8_t> out;
        out.reserve(4096); // growing from 52 bytes trips a GCC 12 -Warray-bounds false positive
        out.resize(sizeof(Elf32_Ehdr), 0);
        Elf32_Ehdr h = header;
        h.e_phnum = static_cast<uint16_t>(segments.size());
        h.e_phoff = layout.phoff = segments.empty() ? 0 : static_cast<uint32_t>(out.size());
        out.resize(out.size() + segments.size() * sizeof(Elf32_Phdr), 0);
        for (size_t i = 0; i < segments.size(); ++i) {
            Elf32_Phdr ph = segments[i].header;
            ph.p_offset = static_cast<uint32_t>(out.size());
            layout.segment_offsets.push_back(ph.p_offset);
            out.insert(out.end(), segments[i].bytes.begin(), segments[i].bytes.end());
            align4(out);
            put(out, layout.phoff + i * sizeof(Elf32_Phdr), ph);
        }
        if (with_sections) write_sections(out, h);
        put(out, 0, h);
        layout.size = out.size();
        return out;
    }

  private:
    void write_sections(std::vector<uint8_t>& out, Elf32_Ehdr& h) {
        std::vector<uint8_t> strtab{0};
        std::vector<uint8_t> symtab(sizeof(Elf32_Sym), 0); // the null symbol
        for (const TestSymbol& s : symbols) {
            Elf32_Sym sym{};
            if (!s.name.empty()) {
                sym.st_name = static_cast<uint32_t>(strtab.size());
                strtab.insert(strtab.end(), s.name.begin(), s.name.end());
                strtab.push_back(0);
            }
            sym.st_value = s.value;
            sym.st_size = s.size;
            sym.st_info = ELF32_ST_INFO(s.bind, s.type);
            sym.st_shndx = s.section;
            append(symtab, sym);
        }
        const uint32_t symtab_offset = static_cast<uint32_t>(out.size());
        out.insert(out.end(), symtab.begin(), symtab.end());
        const uint32_t strtab_offset = static_cast<uint32_t>(out.size());
        out.insert(out.end(), strtab.begin(), strtab.end());
        align4(out);

        Elf32_Shdr sections[5]{};
        sections[text_section] = {.sh_name = 0,
                                  .sh_type = SHT_PROGBITS,
                                  .sh_flags = SHF_ALLOC | SHF_EXECINSTR,
                                  .sh_addr = text_addr,
                                  .sh_offset = layout.segment_offsets.empty() ? 0 : layout.segment_offsets[0],
                                  .sh_size = 0,
                                  .sh_link = 0,
                                  .sh_info = 0,
                                  .sh_addralign = 4,
                                  .sh_entsize = 0};
        sections[data_section] = sections[text_section];
        sections[data_section].sh_flags = SHF_ALLOC | SHF_WRITE;
        sections[data_section].sh_addr = data_addr;
        sections[symtab_section] = {.sh_name = 0,
                                    .sh_type = SHT_SYMTAB,
                                    .sh_flags = 0,
                                    .sh_addr = 0,
                                    .sh_offset = symtab_offset,
                                    .sh_size = static_cast<uint32_t>(symtab.size()),
                                    .sh_link = strtab_section,
                                    .sh_info = 1,
                                    .sh_addralign = 4,
                                    .sh_entsize = sizeof(Elf32_Sym)};
        sections[strtab_section] = {.sh_name = 0,
                                    .sh_type = SHT_STRTAB,
                                    .sh_flags = 0,
                                    .sh_addr = 0,
                                    .sh_offset = strtab_offset,
                                    .sh_size = static_cast<uint32_t>(strtab.size()),
                                    .sh_link = 0,
                                    .sh_info = 0,
                                    .sh_addralign = 1,
                                    .sh_entsize = 0};
        h.e_shoff = layout.shoff = static_cast<uint32_t>(out.size());
        h.e_shnum = 5;
        for (const auto& s : sections)
            append(out, s);
    }
};

inline std::vector<uint8_t> pattern(size_t n, uint8_t seed) {
    std::vector<uint8_t> bytes(n);
    for (size_t i = 0; i < n; ++i)
        bytes[i] = static_cast<uint8_t>(seed + i * 7);
    return bytes;
}

/// A small program: code, initialised data + bss, an empty PT_LOAD and a PT_NOTE, and a scrambled symtab.
inline ElfBuilder valid_program() {
    ElfBuilder b;
    b.add_segment(PT_LOAD, text_addr, pattern(0x80, 0x13), 0x80);
    b.add_segment(PT_NOTE, 0, pattern(8, 0x55), 8);
    b.add_segment(PT_LOAD, data_addr, pattern(8, 0xa0), 0x100);
    b.add_segment(PT_LOAD, 0x1c002000, {}, 0);
    b.symbols = {
        {.name = "counter", .value = data_addr, .size = 4, .type = STT_OBJECT, .section = data_section},
        {.name = "main", .value = text_addr + 0x10, .size = 0x40},
        {.name = "crt0.S", .type = STT_FILE, .section = SHN_ABS, .bind = STB_LOCAL},
        {.name = ".text", .value = text_addr, .type = STT_SECTION, .bind = STB_LOCAL},
        {.name = "_end", .value = data_addr + 0x100, .type = STT_NOTYPE, .section = SHN_ABS},
        {.name = "helper", .value = text_addr + 0x50, .size = 0x10, .bind = STB_LOCAL},
        {.name = "", .value = text_addr + 0x60, .size = 4},
        {.name = "$x", .value = text_addr + 0x10, .type = STT_NOTYPE, .bind = STB_LOCAL},
        {.name = ".LBB0_1", .value = text_addr + 0x4, .type = STT_NOTYPE, .bind = STB_LOCAL},
        {.name = "puts", .type = STT_FUNC, .section = SHN_UNDEF},
        {.name = "buffer",
         .value = data_addr + 0x10,
         .size = 0x20,
         .type = STT_OBJECT,
         .section = data_section},
        {.name = "_start", .value = text_addr, .type = STT_NOTYPE}, // assembly label: size 0, no type
    };
    return b;
}

} // namespace gap8::test::elf
