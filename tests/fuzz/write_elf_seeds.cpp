// Writes the ELF loader's fuzz seeds into the directory given as the only argument: small executables
// (under 1 KiB, so that the fuzzer's -max_len keeps them whole) that reach every part of the reader and
// of loading into the GAP8 memories: code and data with a symbol table, a .bss-only segment, tohost in
// L2, a segment in FC TCDM, no section headers, and a segment outside the memory map.
#include <cstdlib>
#include <elf.h>
#include <fstream>
#include <iostream>
#include <string>

#include "tests/support/elf_builder.h"

int main(int argc, char** argv) {
    using namespace gap8::test::elf;
    if (argc != 2) {
        std::cerr << "usage: write_elf_seeds DIR\n";
        return 2;
    }
    const std::string dir = argv[1];
    auto write = [&](ElfBuilder b, const std::string& name) {
        const auto bytes = b.build();
        std::ofstream out(dir + "/" + name, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!out) {
            std::cerr << "write_elf_seeds: cannot write " << dir << "/" << name << "\n";
            std::exit(1);
        }
    };

    write(valid_program(), "program.elf");

    ElfBuilder bss;
    bss.add_segment(PT_LOAD, text_addr, pattern(0x20, 0x13), 0x20);
    bss.add_segment(PT_LOAD, data_addr, {}, 0x200); // no file bytes: the Ram::write_block null-source case
    bss.symbols = {{.name = "_start", .value = text_addr, .type = STT_NOTYPE}};
    write(bss, "bss_only.elf");

    ElfBuilder tohost;
    tohost.add_segment(PT_LOAD, text_addr, pattern(0x40, 0x21), 0x40);
    tohost.add_segment(PT_LOAD, 0x1B000000, pattern(0x10, 0x42), 0x40); // FC TCDM
    tohost.symbols = {
        {.name = "tohost", .value = data_addr, .size = 4, .type = STT_OBJECT, .section = data_section},
        {.name = "_start", .value = text_addr, .size = 0x40}};
    write(tohost, "tohost.elf");

    ElfBuilder bare = valid_program();
    bare.with_sections = false;
    write(bare, "no_sections.elf");

    ElfBuilder outside;
    outside.add_segment(PT_LOAD, 0x30000000, pattern(0x10, 0x77), 0x10);
    write(outside, "outside.elf");
    return 0;
}
