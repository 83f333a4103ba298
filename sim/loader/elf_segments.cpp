// The PT_LOAD program headers: what goes where in simulated memory.
#include "sim/loader/elf_parts.h"

#include <fmt/format.h>

namespace gap8::loader {
namespace {

Segment read_segment(const FileBytes& file, const Elf32_Phdr& ph, unsigned index) {
    if (ph.p_filesz > ph.p_memsz)
        file.fail(fmt::format("program header {}: file size {} is larger than memory size {}", index,
                              ph.p_filesz, ph.p_memsz));
    if (uint64_t{ph.p_paddr} + ph.p_memsz > (uint64_t{1} << 32))
        file.fail(fmt::format("program header {}: segment at {:#010x} of {} bytes wraps past the end of the "
                              "32-bit address space",
                              index, ph.p_paddr, ph.p_memsz));
    const auto bytes = file.span(ph.p_offset, ph.p_filesz, fmt::format("bytes of segment {}", index));
    return Segment{.paddr = ph.p_paddr, .mem_size = ph.p_memsz, .bytes = {bytes.begin(), bytes.end()}};
}

} // namespace

std::vector<Segment> read_segments(const FileBytes& file, const Elf32_Ehdr& header) {
    if (header.e_phnum == 0) file.fail("no loadable segment: the file has no program headers");
    if (header.e_phentsize != sizeof(Elf32_Phdr))
        file.fail(fmt::format("program header entry size is {}, expected {}", header.e_phentsize,
                              sizeof(Elf32_Phdr)));
    file.require(header.e_phoff, uint64_t{header.e_phnum} * sizeof(Elf32_Phdr), "program header table");

    std::vector<Segment> segments;
    for (unsigned i = 0; i < header.e_phnum; ++i) {
        const auto ph =
            file.read<Elf32_Phdr>(header.e_phoff + uint64_t{i} * sizeof(Elf32_Phdr), "program header");
        if (ph.p_type != PT_LOAD) continue;
        Segment segment = read_segment(file, ph, i);
        if (segment.mem_size != 0) segments.push_back(std::move(segment));
    }
    if (segments.empty())
        file.fail(fmt::format("no loadable segment: none of the {} program headers is a non-empty PT_LOAD",
                              header.e_phnum));
    return segments;
}

} // namespace gap8::loader
