// Entry points of the loader: a file on disk or bytes in memory to a checked ElfImage.
#include "sim/loader/elf.h"
#include "sim/loader/elf_parts.h"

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

ElfImage read_elf(const std::string& path, uint64_t max_file_bytes) {
    return parse_elf(read_file_bytes(path, max_file_bytes), path);
}

} // namespace gap8::loader
