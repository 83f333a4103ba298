// The cluster examples (examples/) run whole on the simulated GAP8: they pass their own
// checks, every core's cycles are accounted for, and runs are deterministic.
#include <catch2/catch.hpp>

#include <filesystem>

#include "platform/gap8/soc.h"
#include "tests/support/test_machine.h"

using namespace gap8;
using Catch::Matchers::Contains;

namespace {

std::string example_path(const std::string& name) {
    return std::string(GAP8SIM_BINARY_DIR) + "/examples/" + name + ".elf";
}

/// instructions + every kind of stall the core records.
uint64_t accounted(const Hart& h, Bus& bus) {
    const CoreStats& s = h.stats;
    uint64_t n = s.instructions() + s.load_use_stall_cycles + s.branch_taken_stall_cycles +
                 s.jump_stall_cycles + s.jalr_dependency_stall_cycles + s.muldiv_stall_cycles +
                 s.csr_stall_cycles + s.trap_entry_cycles + s.unaligned_target_stall_cycles +
                 s.icache_stall_cycles + s.sleep_cycles + s.elw_extra_cycles;
    for (const Region& r : bus.regions())
        n += r.stats.load_stall_cycles + r.stats.store_stall_cycles;
    return n;
}

struct Outcome {
    RunResult result;
    std::string output;
    std::vector<uint64_t> cluster_cycles;
};

Outcome run_example(const std::string& name, std::initializer_list<const char*> overrides = {}) {
    const std::string path = example_path(name);
    if (!std::filesystem::exists(path)) FAIL("not built: " << path);
    Gap8Soc soc(test::default_params(overrides), nullptr);
    soc.load(loader::read_elf(path));
    Outcome o{soc.run(2'000'000'000), soc.stdout_device().output(), {}};
    INFO(o.output);
    REQUIRE(o.result.end == RunResult::End::Exited);
    CHECK(o.result.exit_code == 0);
    CHECK_THAT(o.output, Contains("\nPASS\n"));
    CHECK(soc.fc().hart().cycles == accounted(soc.fc().hart(), soc.fc_bus()));
    Cluster& cl = soc.cluster();
    for (uint32_t i = 0; i < cl.cores(); ++i) {
        INFO("cluster core " << i);
        Hart& h = cl.core(i).hart();
        if (h.stats.instructions() == 0) continue;
        CHECK(h.cycles - cl.start_cycle(i) == accounted(h, cl.core(i).bus()));
        o.cluster_cycles.push_back(h.cycles - cl.start_cycle(i));
    }
    return o;
}

} // namespace

TEST_CASE("fork, barrier and mutex stress passes on 1, 2, 4 and 8 cores", "[cluster][programs]") {
    Outcome o = run_example("sync_stress");
    CHECK_THAT(o.output,
               Contains("8 cores: mutex count 240 (want 240), tas count 1080 (want 1080), errors 0"));
}

TEST_CASE("2D DMA example moves every byte", "[cluster][programs]") {
    Outcome o = run_example("dma_2d");
    CHECK_THAT(o.output, Contains("0 wrong bytes"));
}

TEST_CASE("matmul example is right on 1, 2, 4 and 8 cores", "[cluster][programs]") {
    Outcome o = run_example("matmul");
    for (const char* cores : {"1 cores", "2 cores", "4 cores", "8 cores"})
        CHECK_THAT(o.output, Contains(cores));
    CHECK_THAT(o.output, Contains("0 wrong results"));
}

TEST_CASE("cluster runs are deterministic", "[cluster][programs]") {
    Outcome a = run_example("sync_stress"), b = run_example("sync_stress");
    CHECK(a.output == b.output);
    CHECK(a.cluster_cycles == b.cluster_cycles);
    CHECK(a.result.time_ps == b.result.time_ps);
}

TEST_CASE("the cluster clock changes time, not cluster cycles", "[cluster][programs]") {
    // The cycles each team needs, as the program measures them on cluster core 0, do not depend
    // on the cluster frequency; the run's time does.
    Outcome slow = run_example("sync_stress", {"clocks.cl_mhz=100"});
    Outcome fast = run_example("sync_stress", {"clocks.cl_mhz=175"});
    auto cycles_lines = [](const std::string& out) {
        std::string lines;
        for (size_t p = out.find("cluster cycles"); p != std::string::npos;
             p = out.find("cluster cycles", p + 1))
            lines += out.substr(out.rfind(',', p), p - out.rfind(',', p)) + ";";
        return lines;
    };
    CHECK(cycles_lines(slow.output) == cycles_lines(fast.output));
    CHECK(slow.result.time_ps > fast.result.time_ps);
}
