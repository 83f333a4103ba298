#include "platform/gap8/load_image.h"

#include <algorithm>

#include <fmt/format.h>

namespace gap8 {

namespace {

// Region::find takes at least one byte: a segment of memory size 0 never reaches here (the ELF reader
// drops them), but the end of a bss-only segment may be the end of a RAM.
Region* ram_region(Bus& bus, uint32_t addr, uint32_t size) {
    Region* r = bus.find(addr, std::max<uint32_t>(size, 1));
    return r && r->ram ? r : nullptr;
}

} // namespace

std::string ram_regions_text(const Bus& bus) {
    std::string text;
    for (const Region& r : bus.regions()) {
        if (!r.ram) continue;
        text += fmt::format("{}{} 0x{:08x}..0x{:08x}{}", text.empty() ? "" : ", ", r.name, r.base,
                            uint64_t{r.base} + r.size, r.ram->read_only() ? " (read-only)" : "");
    }
    return text;
}

void load_image(Bus& bus, const loader::ElfImage& image) {
    for (size_t i = 0; i < image.segments.size(); ++i) {
        const loader::Segment& s = image.segments[i];
        if (!ram_region(bus, s.paddr, s.mem_size))
            throw LoadError(fmt::format("{}: segment {} at 0x{:08x}..0x{:08x} ({} bytes) is outside the "
                                        "simulated memory ({})",
                                        image.path, i, s.paddr, uint64_t{s.paddr} + s.mem_size, s.mem_size,
                                        ram_regions_text(bus)));
    }
    const std::optional<uint32_t> tohost = image.symbol("tohost");
    if (tohost) {
        const Region* r = ram_region(bus, *tohost, 4);
        if (!r || r->ram->read_only())
            throw LoadError(fmt::format("{}: symbol tohost at 0x{:08x} is not in a writable RAM, so the "
                                        "program could not end through it ({})",
                                        image.path, *tohost, ram_regions_text(bus)));
    }
    for (const loader::Segment& s : image.segments) {
        Region* r = ram_region(bus, s.paddr, s.mem_size);
        const uint32_t offset = s.paddr - r->base;
        const auto file_bytes = static_cast<uint32_t>(s.bytes.size()); // <= mem_size: the reader checks
        r->ram->write_block(offset, s.bytes);
        r->ram->fill(offset + file_bytes, s.mem_size - file_bytes, 0);
    }
    if (tohost) bus.watch_tohost(*tohost);
}

} // namespace gap8
