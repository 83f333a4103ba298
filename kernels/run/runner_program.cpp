#include "kernels/run/runner_program.h"

#include <cstring>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "platform/gap8/elf_code_regions.h"

namespace gap8::embedded {
extern const unsigned char dronet_runner_elf[];
extern const unsigned long dronet_runner_elf_size;
} // namespace gap8::embedded

namespace gap8::run {

namespace {

uint32_t symbol_or_throw(const loader::ElfImage& elf, const char* name) {
    const std::optional<uint32_t> v = elf.symbol(name);
    if (!v) throw std::runtime_error(fmt::format("the built-in layer runner has no symbol {}", name));
    return *v;
}

} // namespace

RunnerProgram runner_program(const Gap8Params& platform) {
    RunnerProgram p;
    const std::vector<uint8_t> bytes(embedded::dronet_runner_elf,
                                     embedded::dronet_runner_elf + embedded::dronet_runner_elf_size);
    p.elf = loader::parse_elf(bytes, "dronet_runner.elf (built in)");
    p.memory.l2_free_base = symbol_or_throw(p.elf, "_end");
    p.memory.l2_end = platform.memory.l2.base + platform.memory.l2.size_bytes;
    p.memory.l1_heap_bytes =
        symbol_or_throw(p.elf, "_l1_heap_end") - symbol_or_throw(p.elf, "_l1_heap_start");
    p.image_pointer = symbol_or_throw(p.elf, "g_dronet_image");
    // The program is linked for the build's memory map (configs/gap8.yaml): its stacks are at the top of the
    // FC TCDM and of L1, so a configuration that moves or resizes those would run it off its memories. (L2
    // may shrink: the loader checks the segments, the image builder the buffers.)
    const uint32_t l1_end = symbol_or_throw(p.elf, "_cl_stacks_base") +
                            symbol_or_throw(p.elf, "_cl_stack_core0_size") +
                            7 * symbol_or_throw(p.elf, "_cl_stack_size");
    const struct {
        const char* what;
        uint32_t linked, configured;
    } checks[] = {
        {"memory.fc_tcdm (base + size_bytes)", symbol_or_throw(p.elf, "_stack_top"),
         platform.memory.fc_tcdm.base + platform.memory.fc_tcdm.size_bytes},
        {"cluster.tcdm (base + size_bytes)", l1_end,
         platform.cluster.tcdm.base + platform.cluster.tcdm.size_bytes},
    };
    for (const auto& c : checks)
        if (c.linked != c.configured)
            throw std::runtime_error(fmt::format(
                "the built-in layer runner is linked for the build's memory map: {} ends at 0x{:08x} there, "
                "at "
                "0x{:08x} in this configuration (rebuild with the changed configs/gap8.yaml to run it so)",
                c.what, c.linked, c.configured));
    return p;
}

const std::vector<CodeRegionSpec>& runner_code_regions() {
    // The code regions the per-layer table splits the cores' cycles into (kernels/run/README.md).
    static const std::vector<CodeRegionSpec> kRegions = {
        {"im2col", {"pulp_nn_im2col", "pulp_nn_zero_mem"}},
        {"matmul", {"pulp_nn_matmul"}},
        {"dma_wait", {"dory_dma_barrier"}},
        {"l3_wait", {"cl_ram_read_wait"}},
    };
    return kRegions;
}

void load_runner(Gap8Soc& soc, const RunnerProgram& program, const deploy::DeployImage& img) {
    loader::ElfImage elf = program.elf;
    bool patched = false;
    for (loader::Segment& s : elf.segments) {
        if (program.image_pointer >= s.paddr && program.image_pointer + 4 <= s.paddr + s.bytes.size()) {
            std::memcpy(s.bytes.data() + (program.image_pointer - s.paddr), &img.header_l2, 4);
            patched = true;
        }
    }
    if (!patched)
        throw std::runtime_error("the built-in layer runner: g_dronet_image is not in a loaded segment");
    loader::Segment image;
    image.paddr = img.l2_base;
    image.mem_size = uint32_t(img.l2_bytes.size());
    image.bytes = img.l2_bytes;
    elf.segments.push_back(std::move(image));
    soc.load(elf);
    soc.set_code_regions(
        std::make_shared<const CodeRegions>(code_regions_from_elf(program.elf, runner_code_regions())));
    if (img.l3_bytes.size() > soc.l3().size_bytes())
        throw std::runtime_error(
            fmt::format("L3: the network's parameters take {} bytes, the HyperRAM holds {}",
                        img.l3_bytes.size(), soc.l3().size_bytes()));
    if (!img.l3_bytes.empty()) soc.l3().write(0, img.l3_bytes);
}

std::vector<uint8_t> read_l2(Gap8Soc& soc, uint32_t addr, uint32_t bytes) {
    std::vector<uint8_t> out(bytes);
    for (uint32_t i = 0; i < bytes; ++i) {
        uint32_t v = 0;
        if (!soc.fc_bus().peek(addr + i, 1, v))
            throw std::runtime_error(fmt::format("read_l2: 0x{:08x} is not mapped", addr + i));
        out[i] = uint8_t(v);
    }
    return out;
}

void write_l2(Gap8Soc& soc, uint32_t addr, const std::vector<uint8_t>& bytes) {
    for (size_t i = 0; i < bytes.size(); ++i)
        if (!soc.fc_bus().poke(addr + uint32_t(i), 1, bytes[i]))
            throw std::runtime_error(fmt::format("write_l2: 0x{:08x} is not mapped", addr + uint32_t(i)));
}

} // namespace gap8::run
