// The ELF loader against images built byte by byte (tests/support/elf_builder.h), so that every field is
// known.
#include "sim/loader/elf.h"
#include "tests/support/elf_builder.h"

#include <catch2/catch.hpp>
#include <cstddef>
#include <cstring>
#include <elf.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace gap8::loader;
using namespace gap8::test::elf;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::StartsWith;

namespace {

std::vector<uint8_t> prefix(const std::vector<uint8_t>& bytes, size_t length) {
    return {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(length)};
}

/// The ElfError message for `bytes`, or "(no error)"; any other exception fails the test.
std::string error_of(const std::vector<uint8_t>& bytes) {
    try {
        parse_elf(bytes, "t.elf");
    } catch (const ElfError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

// Catch v2 matcher combinations point at their operands, so they must live in one full expression.
#define CHECK_ELF_ERROR(bytes, matcher) CHECK_THAT(error_of(bytes), StartsWith("t.elf: ") && matcher)

TEST_CASE("a valid executable gives its entry, segments and symbols", "[elf]") {
    ElfBuilder b = valid_program();
    const ElfImage image = parse_elf(b.build(), "t.elf");

    CHECK(image.path == "t.elf");
    CHECK(image.entry == text_addr);
    REQUIRE(image.segments.size() == 2); // the PT_NOTE and the empty PT_LOAD are skipped
    CHECK(image.segments[0].paddr == text_addr);
    CHECK(image.segments[0].mem_size == 0x80);
    CHECK(image.segments[0].bytes == pattern(0x80, 0x13));
    CHECK(image.segments[1].paddr == data_addr);
    CHECK(image.segments[1].mem_size == 0x100);
    CHECK(image.segments[1].bytes == pattern(8, 0xa0));

    std::vector<std::string> names;
    for (const Symbol& s : image.symbols)
        names.push_back(s.name);
    CHECK(names == std::vector<std::string>{"_start", "main", "helper", "counter", "buffer", "_end"});
    for (size_t i = 1; i < image.symbols.size(); ++i)
        CHECK(image.symbols[i - 1].value <= image.symbols[i].value);
    CHECK(image.symbols[0].is_function); // an untyped label in .text is code
    CHECK(image.symbols[1].is_function);
    CHECK(image.symbols[1].size == 0x40);
    CHECK_FALSE(image.symbols[3].is_function);
    CHECK_FALSE(image.symbols[5].is_function); // _end: untyped but absolute, not code

    CHECK(image.symbol("main") == text_addr + 0x10);
    CHECK(image.symbol("buffer") == data_addr + 0x10);
    CHECK_FALSE(image.symbol("puts").has_value());
    CHECK_FALSE(image.symbol(".text").has_value());
    CHECK_FALSE(image.symbol(".LBB0_1").has_value());
    CHECK_FALSE(image.symbol("$x").has_value());
}

TEST_CASE("describe names the symbol containing an address", "[elf]") {
    ElfBuilder b = valid_program();
    const ElfImage image = parse_elf(b.build(), "t.elf");

    CHECK(image.describe(text_addr + 0x2c) == "main+0x1c");
    CHECK(image.describe(text_addr + 0x10) == "main");
    CHECK(image.describe(text_addr + 0x4f) == "main+0x3f");
    CHECK(image.describe(text_addr + 0x50) == "helper");
    CHECK(image.describe(text_addr + 0x08) ==
          "_start+0x8");                           // size 0: nearest preceding function, not .LBB0_1
    CHECK(image.describe(text_addr + 0x60) == ""); // past helper's end
    CHECK(image.describe(data_addr + 0x2) == "counter+0x2");
    CHECK(image.describe(data_addr + 0x8) == ""); // between two objects
    CHECK(image.describe(data_addr + 0x2f) == "buffer+0x1f");
    CHECK(image.describe(data_addr + 0x30) == "");
    CHECK(image.describe(text_addr - 1) == "");
    CHECK(image.describe(0xffffffff) == "");
}

TEST_CASE("an executable without section headers loads with no symbols", "[elf]") {
    ElfBuilder b = valid_program();
    b.with_sections = false;
    const ElfImage image = parse_elf(b.build(), "t.elf");
    CHECK(image.segments.size() == 2);
    CHECK(image.symbols.empty());
    CHECK(image.describe(text_addr) == "");
}

TEST_CASE("read_elf reads a file and names it in errors", "[elf]") {
    const auto dir = std::filesystem::temp_directory_path();
    const auto path = dir / "gap8sim_test_elf.elf";
    {
        ElfBuilder b = valid_program();
        const auto bytes = b.build();
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
    const ElfImage image = read_elf(path.string());
    std::filesystem::remove(path);
    CHECK(image.path == path.string());
    CHECK(image.entry == text_addr);
    CHECK(image.symbol("main") == text_addr + 0x10);

    CHECK_THROWS_AS(read_elf("/nonexistent/dir/prog.elf"), ElfError);
    CHECK_THROWS_WITH(read_elf("/nonexistent/dir/prog.elf"),
                      StartsWith("/nonexistent/dir/prog.elf: ") && Contains("cannot open"));
    CHECK_THROWS_WITH(read_elf(dir.string()),
                      StartsWith(dir.string() + ": ") && Contains("a directory, not a regular file"));
}

TEST_CASE("read_elf refuses what is not a regular file, and files past the limit, without reading them",
          "[elf]") {
    // /dev/zero never ends: read, it would fill memory.
    CHECK_THROWS_WITH(read_elf("/dev/zero"),
                      Equals("/dev/zero: a character device, not a regular file; nothing was read"));
    // A FIFO without a writer: opening it to read would wait for one for ever.
    const auto fifo = std::filesystem::temp_directory_path() / "gap8sim_test_elf.fifo";
    std::filesystem::remove(fifo);
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    CHECK_THROWS_WITH(read_elf(fifo.string()), StartsWith(fifo.string() + ": a FIFO (named pipe), not a "
                                                                          "regular file"));
    std::filesystem::remove(fifo);

    const auto path = std::filesystem::temp_directory_path() / "gap8sim_test_elf_limit.elf";
    const auto bytes = valid_program().build();
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
    CHECK_NOTHROW(read_elf(path.string(), bytes.size())); // exactly the limit
    CHECK_THROWS_WITH(
        read_elf(path.string(), bytes.size() - 1),
        Equals(fmt::format("{}: the file is longer than {} bytes, the most an ELF file may have "
                           "here; nothing was loaded",
                           path.string(), bytes.size() - 1)));
    // The default limit, 64 MiB, on a sparse file one byte longer: refused before it is read.
    std::filesystem::resize_file(path, kMaxElfFileBytes + 1);
    CHECK_THROWS_WITH(read_elf(path.string()), Contains("longer than 67108864 bytes (64 MiB)"));
    std::filesystem::resize_file(path, bytes.size());
    CHECK_NOTHROW(read_elf(path.string()));
    std::filesystem::remove(path);
}

TEST_CASE("files that are not ELF32 little-endian RISC-V executables are rejected", "[elf]") {
    ElfBuilder b = valid_program();
    const auto ok = b.build();
    const std::vector<uint8_t> empty, exe{'M', 'Z', 0x90, 0};
    CHECK_ELF_ERROR(empty, Contains("not an ELF"));
    CHECK_ELF_ERROR(exe, Contains("not an ELF") && Contains("bad magic 4d 5a 90 00"));
    CHECK_ELF_ERROR(prefix(ok, 2), Contains("not an ELF"));

    auto elf64 = ok;
    elf64[EI_CLASS] = ELFCLASS64;
    CHECK_ELF_ERROR(elf64, Contains("wrong class") && Contains("ELF64"));

    auto big = ok;
    big[EI_DATA] = ELFDATA2MSB;
    CHECK_ELF_ERROR(big, Contains("big-endian"));

    auto x86 = ok;
    put<uint16_t>(x86, offsetof(Elf32_Ehdr, e_machine), EM_X86_64);
    CHECK_ELF_ERROR(x86,
                    Contains("wrong machine") && Contains("62") && Contains("x86-64") && Contains("243"));
    auto unknown = ok;
    put<uint16_t>(unknown, offsetof(Elf32_Ehdr, e_machine), 4321);
    CHECK_ELF_ERROR(unknown, Contains("wrong machine") && Contains("4321"));

    auto dyn = ok;
    put<uint16_t>(dyn, offsetof(Elf32_Ehdr, e_type), ET_DYN);
    CHECK_ELF_ERROR(dyn, Contains("not an executable") && Contains("ET_DYN"));
    auto rel = ok;
    put<uint16_t>(rel, offsetof(Elf32_Ehdr, e_type), ET_REL);
    CHECK_ELF_ERROR(rel, Contains("not an executable") && Contains("ET_REL"));
}

TEST_CASE("truncated files are rejected, with overflow-safe bounds", "[elf]") {
    ElfBuilder b = valid_program();
    const auto ok = b.build();
    const Layout layout = b.layout;
    CHECK_ELF_ERROR(prefix(ok, 10), Contains("truncated") && Contains("identification"));
    CHECK_ELF_ERROR(prefix(ok, 30), Contains("truncated") && Contains("ELF header"));

    auto ph_past = ok;
    put<uint32_t>(ph_past, offsetof(Elf32_Ehdr, e_phoff), static_cast<uint32_t>(ok.size() - 16));
    CHECK_ELF_ERROR(ph_past, Contains("truncated") && Contains("program header table"));
    auto ph_wrap = ok; // 0xfffffff0 + 4 * 32 wraps to 0x70 in 32 bits
    put<uint32_t>(ph_wrap, offsetof(Elf32_Ehdr, e_phoff), 0xfffffff0);
    CHECK_ELF_ERROR(ph_wrap, Contains("truncated") && Contains("program header table"));

    const size_t seg0 = layout.phoff;
    auto seg_past = ok;
    put<uint32_t>(seg_past, seg0 + offsetof(Elf32_Phdr, p_offset), static_cast<uint32_t>(ok.size() - 4));
    CHECK_ELF_ERROR(seg_past, Contains("truncated") && Contains("segment 0"));
    auto seg_wrap = ok; // 0xffffff00 + 0x180 wraps to 0x80
    put<uint32_t>(seg_wrap, seg0 + offsetof(Elf32_Phdr, p_offset), 0xffffff00);
    put<uint32_t>(seg_wrap, seg0 + offsetof(Elf32_Phdr, p_filesz), 0x180);
    put<uint32_t>(seg_wrap, seg0 + offsetof(Elf32_Phdr, p_memsz), 0x180);
    CHECK_ELF_ERROR(seg_wrap, Contains("truncated") && Contains("segment 0"));

    auto sh_wrap = ok;
    put<uint32_t>(sh_wrap, offsetof(Elf32_Ehdr, e_shoff), 0xffffffc0);
    CHECK_ELF_ERROR(sh_wrap, Contains("truncated") && Contains("section header table"));
    auto sh_past = ok;
    put<uint16_t>(sh_past, offsetof(Elf32_Ehdr, e_shnum), 6);
    CHECK_ELF_ERROR(sh_past, Contains("truncated") && Contains("section header table"));

    const size_t symtab = layout.section_header(symtab_section);
    auto sym_wrap = ok;
    put<uint32_t>(sym_wrap, symtab + offsetof(Elf32_Shdr, sh_offset), 0xfffffff0);
    CHECK_ELF_ERROR(sym_wrap, Contains("truncated") && Contains("symbol table"));
    auto sym_big = ok;
    put<uint32_t>(sym_big, symtab + offsetof(Elf32_Shdr, sh_size), 0x10000 * sizeof(Elf32_Sym));
    CHECK_ELF_ERROR(sym_big, Contains("truncated") && Contains("symbol table"));

    const size_t strtab = layout.section_header(strtab_section);
    auto str_big = ok;
    put<uint32_t>(str_big, strtab + offsetof(Elf32_Shdr, sh_size), 0xffffffff);
    CHECK_ELF_ERROR(str_big, Contains("truncated") && Contains("string table"));
    auto str_wrap = ok;
    put<uint32_t>(str_wrap, strtab + offsetof(Elf32_Shdr, sh_offset), 0xffffff80);
    CHECK_ELF_ERROR(str_wrap, Contains("truncated") && Contains("string table"));
}

TEST_CASE("inconsistent headers and tables are rejected", "[elf]") {
    ElfBuilder b = valid_program();
    const auto ok = b.build();
    const Layout layout = b.layout;
    auto bigger = ok;
    put<uint32_t>(bigger, layout.phoff + offsetof(Elf32_Phdr, p_filesz), 0x81);
    CHECK_ELF_ERROR(bigger, Contains("program header 0") && Contains("file size 129") &&
                                Contains("larger than memory size 128"));

    auto wraps = ok;
    put<uint32_t>(wraps, layout.phoff + offsetof(Elf32_Phdr, p_paddr), 0xffffffc0);
    CHECK_ELF_ERROR(wraps, Contains("wraps past the end of the 32-bit address space"));

    auto phentsize = ok;
    put<uint16_t>(phentsize, offsetof(Elf32_Ehdr, e_phentsize), 56);
    CHECK_ELF_ERROR(phentsize, Contains("program header entry size is 56"));

    const size_t first_sym = b.layout.section_header(symtab_section);
    Elf32_Shdr symtab_header;
    std::memcpy(&symtab_header, ok.data() + first_sym, sizeof symtab_header);
    auto bad_name = ok; // symbol 1's st_name far outside .strtab
    put<uint32_t>(bad_name, symtab_header.sh_offset + sizeof(Elf32_Sym) + offsetof(Elf32_Sym, st_name), 5000);
    CHECK_ELF_ERROR(bad_name, Contains("symbol 1") && Contains("outside the string table"));

    auto bad_link = ok;
    put<uint32_t>(bad_link, first_sym + offsetof(Elf32_Shdr, sh_link), text_section);
    CHECK_ELF_ERROR(bad_link, Contains("not a string table"));
}

TEST_CASE("an executable with nothing to load is rejected", "[elf]") {
    ElfBuilder no_headers = valid_program();
    no_headers.segments.clear();
    CHECK_ELF_ERROR(no_headers.build(), Contains("no loadable segment"));

    ElfBuilder only_empty;
    only_empty.add_segment(PT_NOTE, 0, pattern(8, 1), 8);
    only_empty.add_segment(PT_LOAD, text_addr, {}, 0);
    CHECK_ELF_ERROR(only_empty.build(), Contains("no loadable segment"));
}

TEST_CASE("every truncation and byte flip of a valid image either loads or throws ElfError", "[elf]") {
    ElfBuilder b = valid_program();
    const auto ok = b.build();
    REQUIRE_NOTHROW(parse_elf(ok, "t.elf"));

    // The section headers come last, so every proper prefix must fail, and fail cleanly.
    size_t rejected = 0;
    for (size_t length = 0; length < ok.size(); ++length) {
        if (error_of(prefix(ok, length)) != "(no error)") ++rejected;
    }
    CHECK(rejected == ok.size());

    // Byte flips may or may not make an image invalid; what they may not do is crash or return garbage.
    for (size_t i = 0; i < ok.size(); ++i)
        for (const uint8_t mask : {uint8_t{0x01}, uint8_t{0x80}, uint8_t{0xff}}) {
            auto flipped = ok;
            flipped[i] ^= mask;
            try {
                const ElfImage image = parse_elf(flipped, "t.elf");
                REQUIRE_FALSE(image.segments.empty());
                for (const Segment& s : image.segments)
                    REQUIRE(s.bytes.size() <= s.mem_size);
                for (size_t k = 1; k < image.symbols.size(); ++k)
                    REQUIRE(image.symbols[k - 1].value <= image.symbols[k].value);
            } catch (const ElfError&) {
            }
        }
}

TEST_CASE("the clang-built hello example loads", "[elf]") {
    // The build makes it (examples/CMakeLists.txt), so it must be there.
    const std::string path = std::string(GAP8SIM_BINARY_DIR) + "/examples/hello.elf";
    REQUIRE(std::filesystem::exists(path));
    const ElfImage image = read_elf(path);
    CHECK(image.entry == 0x1C000000u); // _start at the L2 base (platform/target/link.ld.in)
    CHECK(image.symbol("_start") == image.entry);
    CHECK_FALSE(image.segments.empty());
    const auto main_addr = image.symbol("main");
    REQUIRE(main_addr.has_value());
    CHECK(image.describe(*main_addr) == "main");
}
