// Watchpoints through the bus's slow path (Bus::set_watcher): a watched RAM's accesses leave the fast path,
// reach the watcher, and cost exactly what they cost on the fast path; on a whole program (matmul on 9
// cores) every cycle count and counter is the same with the cluster's L1 watched as without.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "platform/gap8/soc.h"
#include "sim/mem/bus.h"
#include "tests/support/test_machine.h"

using namespace gap8;

namespace {

struct CountingWatcher : AccessWatcher {
    uint64_t loads = 0, stores = 0;
    void on_access(const Bus&, const Ram&, uint32_t, uint32_t, bool is_write) override {
        ++(is_write ? stores : loads);
    }
};

struct TimedBus {
    uint64_t cycles = 0;
    RunControl run;
    Ram ram{"ram", 0x1000};
    Bus bus{BusClient{.cycles = &cycles}, run};
    TimedBus() {
        bus.add({.name = "ram", .base = 0x1c000000, .size = 0x1000, .latency_cycles = 3, .ram = &ram});
    }
    /// Loads and stores of every size and alignment; what they cost.
    uint64_t exercise() {
        const uint64_t before = cycles;
        for (uint32_t a = 0; a < 16; ++a) {
            bus.store<uint8_t>(0x1c000100 + a, a);
            bus.store<uint16_t>(0x1c000200 + 2 * a, a);
            bus.store<uint32_t>(0x1c000300 + 4 * a, a);
            (void)bus.load<uint32_t>(0x1c000300 + 4 * a);
            (void)bus.load<uint16_t>(0x1c000200 + a); // misaligned ones too
        }
        return cycles - before;
    }
};

std::string example(const char* name) {
    return std::string(GAP8SIM_BINARY_DIR) + "/examples/" + name + ".elf";
}

} // namespace

TEST_CASE("watch: a watched RAM's accesses reach the watcher and cost what they cost unwatched",
          "[gdb][mem]") {
    TimedBus plain, watched;
    CountingWatcher w;
    watched.bus.set_watcher(&w, {&watched.ram});
    CHECK(watched.exercise() == plain.exercise());
    CHECK(w.stores == 48);
    CHECK(w.loads == 32);
    const AccessStats& a = plain.bus.regions()[1].stats;
    const AccessStats& b = watched.bus.regions()[1].stats;
    CHECK(a.loads == b.loads);
    CHECK(a.stores == b.stores);
    CHECK(a.load_stall_cycles == b.load_stall_cycles);
    CHECK(a.misaligned == b.misaligned);
    // Unwatched again: the fast path, and the watcher hears nothing more.
    watched.bus.set_watcher(nullptr, {});
    watched.exercise();
    CHECK(w.stores == 48);
}

TEST_CASE("watch: matmul with the cluster's L1 watched on every core's bus runs cycle for cycle the same",
          "[gdb][programs]") {
    if (!std::filesystem::exists(example("matmul"))) FAIL("not built: " << example("matmul"));
    auto run = [](CountingWatcher* w) {
        Gap8Soc soc(test::default_params(), nullptr);
        soc.load(loader::read_elf(example("matmul")));
        if (w) {
            soc.fc().bus().set_watcher(w, {&soc.cluster().l1()});
            for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
                soc.cluster().core(i).bus().set_watcher(w, {&soc.cluster().l1()});
        }
        const RunResult r = soc.run(2'000'000'000);
        std::vector<uint64_t> v{uint64_t(r.end), uint64_t(r.exit_code), r.fc_cycles, uint64_t(r.time_ps)};
        for (uint32_t i = 0; i < soc.cluster().cores(); ++i) {
            const Hart& h = soc.cluster().core(i).hart();
            v.insert(v.end(), {h.cycles, h.stats.instructions(), h.stats.sleep_cycles});
            for (const Region& reg : soc.cluster().core(i).bus().regions())
                v.insert(v.end(), {reg.stats.loads, reg.stats.stores, reg.stats.load_stall_cycles,
                                   reg.stats.store_stall_cycles, reg.stats.contention_cycles});
        }
        return v;
    };
    CountingWatcher w;
    const auto plain = run(nullptr);
    const auto watched = run(&w);
    CHECK(plain[0] == uint64_t(StopReason::Exited));
    CHECK(plain[1] == 0);
    CHECK(watched == plain);
    CHECK(w.loads > 100000); // the kernel's L1 loads all took the slow path
    CHECK(w.stores > 10000);
}
