#pragma once
// The layer runner's program (kernels/target/runner, built with the project and embedded in gap8sim): where
// it leaves room for the deployment image, and how the image goes into the simulated GAP8's memories.
#include <cstdint>
#include <vector>

#include "kernels/deploy/image.h"
#include "platform/gap8/params.h"
#include "platform/gap8/soc.h"
#include "sim/loader/elf.h"

namespace gap8::run {

struct RunnerProgram {
    loader::ElfImage elf;
    deploy::RunnerMemory memory;
    uint32_t image_pointer = 0; ///< address of g_dronet_image, the variable the host sets to the header
};

/// The embedded runner ELF, checked (symbols _end, _l1_heap_start, _l1_heap_end, g_dronet_image).
RunnerProgram runner_program(const Gap8Params& platform);

/// Loads the program with the image's L2 bytes as one more segment and the header's address in
/// g_dronet_image, and fills L3 with the blobs.
/// The four code regions the per-layer table splits the cores' cycles into: im2col, matmul, dma_wait,
/// l3_wait (function-name prefixes of the runner's ELF).
const std::vector<CodeRegionSpec>& runner_code_regions();

void load_runner(Gap8Soc& soc, const RunnerProgram& program, const deploy::DeployImage& img);

/// `bytes` bytes of L2 (or any FC-visible memory) at `addr`, read without timing.
std::vector<uint8_t> read_l2(Gap8Soc& soc, uint32_t addr, uint32_t bytes);
/// Writes `bytes` at `addr` without timing (the camera's frame between two inferences).
void write_l2(Gap8Soc& soc, uint32_t addr, const std::vector<uint8_t>& bytes);

} // namespace gap8::run
