// The activity registry (sim/engine/activity_registry.h): counters registered once by path, values
// computed for a requested time, and on a whole program the cores' time in each state adds up.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "platform/gap8/soc.h"
#include "tests/support/test_machine.h"

using namespace gap8;

TEST_CASE("activity registry: paths are unique, children keep registration order", "[activity]") {
    ActivityRegistry reg;
    uint64_t a = 3, b = 4;
    reg.add("x/core1/loads", ActivityUnit::Count, &a);
    reg.add("x/core0/loads", ActivityUnit::Count, &b);
    reg.add_computed(
        "x/core0/twice", ActivityUnit::Cycles,
        [](const void* p, TimePs at) { return *(const uint64_t*)p + at; }, &b);
    CHECK_THROWS_AS(reg.add("x/core1/loads", ActivityUnit::Count, &b), std::logic_error);
    CHECK_THROWS_AS(reg.add("x/", ActivityUnit::Count, &b), std::logic_error);
    CHECK(reg.children("x") == std::vector<std::string>{"core1", "core0"});
    CHECK(reg.children("x/core0") == std::vector<std::string>{"loads", "twice"});
    CHECK(reg.value("x/core1/loads") == 3);
    a = 7; // a counter is read where it lies
    CHECK(reg.value("x/core1/loads") == 7);
    CHECK(reg.value("x/core0/twice", 10) == 14);
    CHECK_THROWS_AS(reg.value("x/core2/loads"), std::out_of_range);
}

namespace {

std::string example(const char* name) {
    return std::string(GAP8SIM_BINARY_DIR) + "/examples/" + name + ".elf";
}

} // namespace

TEST_CASE("activity: every cycle of every core is running, stalled, asleep or before its start",
          "[activity][programs]") {
    if (!std::filesystem::exists(example("matmul"))) FAIL("not built: " << example("matmul"));
    Gap8Soc soc(test::default_params(), nullptr);
    soc.load(loader::read_elf(example("matmul")));
    RunResult r = soc.run(2'000'000'000);
    REQUIRE(r.end == RunResult::End::Exited);
    const ActivityRegistry& reg = soc.activity();
    const TimePs t = r.time_ps;
    for (const std::string core : {"fc", "cluster/core0", "cluster/core5"}) {
        INFO(core);
        const uint64_t running = reg.value(core + "/state/running", t),
                       stalled = reg.value(core + "/state/stalled", t),
                       asleep = reg.value(core + "/state/asleep", t), cycles = reg.value(core + "/cycles", t);
        CHECK(running + stalled + asleep == cycles);
        // One issue cycle per instruction: the rest is in the stall counters.
        uint64_t insns = 0;
        for (const std::string& cls : reg.children(core + "/insn"))
            for (const std::string& power : reg.children(core + "/insn/" + cls)) {
                const std::string p = core + "/insn/" + cls + "/" + power;
                insns += reg.value(p + "/rv32") + reg.value(p + "/rvc");
            }
        CHECK(running == insns);
        CHECK(asleep > 0); // the FC waits for the cluster, the cluster cores for their next fork
    }
    CHECK(reg.value("cluster/core0/state/off", t) == reg.value("cluster/core0/start_cycle"));
    // L2 counts its accesses by initiator: the FC's and the cluster cores' (the code they fetch
    // misses the icache into L2 through the bus, the data they read from it).
    CHECK(reg.value("mem/l2/fc/loads") > 0);
    CHECK(reg.value("mem/l1/cluster/core0/loads") > 0);
    CHECK(reg.value("mem/l2/fc/external") == 1);
    CHECK(reg.value("mem/fc_tcdm/fc/external") == 0);
    CHECK(reg.value("cluster/dma/bytes_to_l1") > 0);
    // The matmul kernel's dot products count as SIMD dot products, the kernel's other SIMD as SIMD.
    CHECK(reg.value("cluster/core0/insn/simd/simd_dot/rv32") > 0);
    CHECK(reg.value("cluster/core0/insn/simd/simd_dot/rv32") ==
          soc.cluster().core(0).hart().stats.of_power_class(PowerClass::SimdDot));
}

TEST_CASE("activity: time asleep is settled up to any requested time", "[activity][programs]") {
    if (!std::filesystem::exists(example("matmul"))) FAIL("not built: " << example("matmul"));
    Gap8Soc soc(test::default_params(), nullptr);
    soc.load(loader::read_elf(example("matmul")));
    // Stopped while the cluster computes and the FC sleeps on its event unit.
    RunResult r = soc.run(300'000);
    REQUIRE(r.end == RunResult::End::Limit);
    REQUIRE(soc.fc_sleeping());
    const ActivityRegistry& reg = soc.activity();
    const ClockDomain& fc = soc.fc_domain();
    const uint64_t at = fc.cycle_at(r.time_ps);
    const uint64_t asleep = reg.value("fc/state/asleep", r.time_ps);
    CHECK(reg.value("fc/cycles", r.time_ps) == at);
    // 1000 FC cycles later the FC has slept 1000 cycles more, and its cycles span that time too.
    CHECK(reg.value("fc/state/asleep", fc.time_of_cycle(at + 1000)) == asleep + 1000);
    CHECK(reg.value("fc/cycles", fc.time_of_cycle(at + 1000)) == at + 1000);
    CHECK(reg.value("fc/state/running", fc.time_of_cycle(at + 1000)) ==
          reg.value("fc/state/running", r.time_ps));
}
