// libFuzzer target: the ELF loader must turn any bytes into a checked image or an ElfError, never a
// crash, a sanitizer report or an allocation the file size does not justify; every segment it returns
// lies inside the file and inside the 32-bit address space. Each image that parses is then loaded into
// the default GAP8 memories (the FC's view: ROM, FC TCDM and its alias, L2) by the code Gap8Soc::load
// uses, which must load it or throw LoadError, having written nothing.
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <vector>

#include "platform/gap8/load_image.h"
#include "sim/loader/elf.h"
#include "tests/support/fc_memories.h"

namespace {

using namespace gap8;

void require(bool ok) {
    if (!ok) std::abort();
}

/// The default memory map with the FC TCDM alias, as the SoC maps it: built once, reused by every input.
struct Memories : test::FcMemories {
    Memories() : FcMemories(true) {}
};

void check_image(const loader::ElfImage& image, const uint8_t* data, size_t size) {
    require(!image.segments.empty());
    for (const loader::Segment& s : image.segments) {
        require(s.mem_size != 0 && s.bytes.size() <= s.mem_size);
        require(uint64_t{s.paddr} + s.mem_size <= (uint64_t{1} << 32));
        // The file bytes of a segment are a range of the file.
        require(s.bytes.size() <= size);
        if (!s.bytes.empty())
            require(std::search(data, data + size, s.bytes.begin(), s.bytes.end()) != data + size);
    }
    for (size_t k = 1; k < image.symbols.size(); ++k)
        require(image.symbols[k - 1].value <= image.symbols[k].value);
    for (const loader::Symbol& s : image.symbols) {
        require(!s.name.empty());
        (void)image.describe(s.value);
        (void)image.describe(s.value + s.size);
    }
}

/// Where a segment went: the RAM and the offset in it (FC TCDM is also mapped at its alias, 0x0).
struct Placement {
    const Ram* ram;
    uint64_t begin, end;
};

Placement placement(Bus& bus, const loader::Segment& s) {
    const Region* r = bus.find(s.paddr, s.mem_size);
    require(r && r->ram);
    const uint64_t begin = s.paddr - r->base;
    return {r->ram, begin, begin + s.mem_size};
}

/// After a load, the bytes of every segment that no later one overwrites (in the same RAM, through any
/// window) are in memory, the rest of the segment zero-filled.
void check_loaded(Bus& bus, const loader::ElfImage& image) {
    const auto& segs = image.segments;
    for (size_t i = 0; i < segs.size(); ++i) {
        const Placement p = placement(bus, segs[i]);
        const bool overwritten = std::any_of(segs.begin() + i + 1, segs.end(), [&](const loader::Segment& t) {
            const Placement q = placement(bus, t);
            return q.ram == p.ram && q.begin < p.end && q.end > p.begin;
        });
        if (overwritten) continue;
        // Spot checks: the first and last byte of the file part and of the zero-filled part.
        const uint64_t file_bytes = segs[i].bytes.size(), mem_bytes = segs[i].mem_size;
        for (uint64_t off : {uint64_t{0}, mem_bytes - 1, file_bytes, file_bytes - 1}) {
            if (off >= mem_bytes) continue; // also file_bytes - 1 for no file bytes (it wraps)
            uint32_t v = 0;
            require(bus.peek(static_cast<uint32_t>(segs[i].paddr + off), 1, v));
            require(v == (off < file_bytes ? segs[i].bytes[off] : 0));
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static Memories* memories = new Memories; // never freed: libFuzzer exits without running destructors
    const std::vector<uint8_t> file(data, data + size);
    loader::ElfImage image;
    try {
        image = loader::parse_elf(file, "fuzz.elf");
    } catch (const loader::ElfError&) {
        return 0; // the expected outcome for most inputs
    }
    check_image(image, data, size);
    try {
        load_image(memories->bus, image);
    } catch (const LoadError&) {
        return 0;
    }
    check_loaded(memories->bus, image);
    return 0;
}
