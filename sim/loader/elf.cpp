// Entry points of the loader: a file on disk or bytes in memory to a checked ElfImage.
#include "sim/loader/elf.h"
#include "sim/loader/elf_parts.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>

namespace gap8::loader {

ElfImage parse_elf(const std::vector<uint8_t>& file, const std::string& name) {
    const FileBytes bytes(file, name);
    const Elf32_Ehdr header = read_header(bytes);
    ElfImage image;
    image.path = name;
    image.entry = header.e_entry;
    image.segments = read_segments(bytes, header);
    image.symbols = read_symbols(bytes, header);
    return image;
}

ElfImage read_elf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ElfError(fmt::format("{}: cannot open file: {}", path, std::strerror(errno)));
    std::vector<uint8_t> file;
    std::array<char, 16384> chunk;
    do {
        in.read(chunk.data(), chunk.size());
        file.insert(file.end(), chunk.begin(), chunk.begin() + in.gcount());
    } while (in);
    // A directory opens but cannot be read: read() sets badbit.
    if (in.bad()) throw ElfError(fmt::format("{}: cannot read file: {}", path, std::strerror(errno)));
    return parse_elf(file, path);
}

} // namespace gap8::loader
