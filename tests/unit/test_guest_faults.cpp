// Guest faults that are not plain "nothing mapped there": a store to the read-only ROM, a write to the
// BOOTADDR of a core the cluster does not have, and bad DMA commands. Each stops the run as an unhandled
// trap does (RunResult::End::Fault) with the core, the pc and what really happened.
#include <catch2/catch.hpp>

#include <filesystem>

#include "platform/gap8/soc.h"
#include "sim/cluster/cluster_ctrl.h"
#include "tests/support/test_machine.h"

#include <gap8/regs.h>

using namespace gap8;
using Catch::Matchers::Contains;

namespace {

struct Ran {
    RunResult result;
    std::string output;
    loader::ElfImage image;
};

/// Runs tests/programs/NAME.elf, with `which` poked first if given.
Ran run_program(const std::string& name, std::initializer_list<const char*> overrides = {},
                std::optional<uint32_t> which = {}) {
    const std::string path = std::string(GAP8SIM_BINARY_DIR) + "/tests/programs/" + name + ".elf";
    if (!std::filesystem::exists(path)) FAIL("not built: " << path);
    Ran r{{}, {}, loader::read_elf(path)};
    Gap8Soc soc(test::default_params(overrides), nullptr);
    soc.load(r.image);
    if (which) REQUIRE(soc.fc_bus().poke(*r.image.symbol("which"), 4, *which));
    r.result = soc.run(10'000'000);
    r.output = soc.stdout_device().output();
    return r;
}

/// A 32-bit sw, or a compressed c.sw / c.swsp.
bool is_word_store(uint32_t bits) {
    if ((bits & 3) == 3) return (bits & 0x7F) == 0x23 && ((bits >> 12) & 7) == 2;
    const uint32_t op = bits & 3, funct3 = (bits >> 13) & 7;
    return funct3 == 6 && (op == 0 || op == 2);
}

} // namespace

TEST_CASE("a store to the ROM is a store access fault that says the ROM is read-only", "[faults][programs]") {
    const Ran r = run_program("rom_store");
    REQUIRE(r.result.end == RunResult::End::Fault);
    REQUIRE(r.result.fault);
    const Fault& f = *r.result.fault;
    CHECK(r.result.fault_core == "fc");
    CHECK(f.cause == TrapCause::StoreAccessFault);
    CHECK(f.tval == 0x1A000010);
    CHECK(f.reason == "is in rom, which is read-only");
    CHECK_FALSE(f.is_device_fault());
    CHECK_THAT(r.output, Contains("about to store") && !Contains("ERROR"));
}

TEST_CASE("an unmapped store still says nothing more than its address", "[faults][programs]") {
    const Ran r = run_program("unmapped_store");
    REQUIRE(r.result.fault);
    CHECK(r.result.fault->cause == TrapCause::StoreAccessFault);
    CHECK(r.result.fault->reason.empty());
}

TEST_CASE("BOOTADDR of a core the cluster does not have is refused with that reason", "[faults][cluster]") {
    ClockDomain domain("cluster", 100'000'000);
    ClusterCtrl ctrl(domain, 4, [](uint32_t, uint32_t, uint64_t) {});
    MemRequest ok{
        .offset = GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(3), .size = 4, .data = 0x1C000100, .is_write = true};
    CHECK(ctrl.access(ok));
    MemRequest missing{
        .offset = GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(5), .size = 4, .data = 1, .is_write = true};
    CHECK_FALSE(ctrl.access(missing));
    REQUIRE(missing.refusal);
    CHECK(std::string(missing.refusal) ==
          "is BOOTADDR of cluster core 5, and the cluster has 4 cores (cluster.cores): no such core");
    MemRequest read{.offset = GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(4), .size = 4};
    CHECK_FALSE(ctrl.access(read));
    REQUIRE(read.refusal);
    CHECK_THAT(std::string(read.refusal), Contains("cluster core 4"));
    // Past the 8 registers the unit decodes: nothing there, no reason.
    MemRequest beyond{.offset = GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(8), .size = 4, .data = 1, .is_write = true};
    CHECK_FALSE(ctrl.access(beyond));
    CHECK(beyond.refusal == nullptr);

    const Ran r = run_program("bootaddr_store", {"cluster.cores=4"});
    REQUIRE(r.result.end == RunResult::End::Fault);
    REQUIRE(r.result.fault);
    CHECK(r.result.fault->cause == TrapCause::StoreAccessFault);
    CHECK(r.result.fault->tval == 0x10200000 + GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(5));
    CHECK_THAT(r.result.fault->reason, Contains("no such core"));
    // With 8 cores the same write is an ordinary BOOTADDR write.
    const Ran eight = run_program("bootaddr_store");
    CHECK(eight.result.end == RunResult::End::Exited);
}

TEST_CASE("a bad DMA command is a guest fault of the core that sent it, at the store that completed it",
          "[faults][dma][programs]") {
    struct Case {
        uint32_t which;
        const char* reason;
    };
    for (const Case& c : {Case{1, "mchan channel 0: L1 range 0x1000fff8 + 16 bytes is outside the TCDM"},
                          Case{2, "mchan channel 0: 2D command of 64 bytes with a line length of 0"},
                          Case{3, "mchan channel 0: ext range 0x1b000100 + 16 bytes is outside L2"},
                          Case{4, "mchan channel 0: ext range 0x1c07fff8 + 16 bytes is outside L2"}}) {
        INFO("which = " << c.which);
        const Ran r = run_program("dma_faults", {}, c.which);
        CHECK(r.result.end == RunResult::End::Fault);
        REQUIRE(r.result.fault);
        const Fault& f = *r.result.fault;
        CHECK(r.result.fault_core == "cl0");
        CHECK(f.is_device_fault());
        CHECK(f.device == "dma");
        CHECK_THAT(f.reason, Contains(c.reason));
        CHECK(f.insn_valid);
        CHECK(is_word_store(f.insn_bits)); // the store of the command's last word to QUEUE
        CHECK_THAT(r.image.describe(f.pc), Contains("dma"));
        CHECK_THAT(r.output, Contains("sends bad DMA command") && !Contains("not reached"));
    }
}
