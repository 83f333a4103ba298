// The seams between the memory layer and the core layer (sim/README.md): the bus reports a refused
// access as a MemFault that the core maps to its trap, and a RAM's decode cache lives in the core layer.
#include <array>
#include <cstdint>

#include <catch2/catch.hpp>

#include "sim/core/decode_cache.h"
#include "sim/core/mem_fault_trap.h"
#include "sim/isa/exec_common.h"
#include "sim/mem/bus.h"

using namespace gap8;

namespace {
struct OneRamBus {
    uint64_t cycles = 0;
    RunControl run;
    Ram ram{"ram", 0x100};
    Bus bus{BusClient{.cycles = &cycles}, run}; // RAM only: nothing stops the run loop
    OneRamBus() { bus.add(RegionSpec{.name = "ram", .base = 0x1000, .size = 0x100, .ram = &ram}); }
};

MemFault fault_of(auto&& access) {
    try {
        access();
    } catch (const MemFault& f) {
        return f;
    }
    FAIL("no MemFault");
    return {};
}

uint32_t nop(Hart&, const Decoded&, uint32_t pc) { return pc + 4; }
} // namespace

TEST_CASE("the bus reports a refused access as a MemFault with its kind and address", "[mem]") {
    OneRamBus b;
    MemFault f = fault_of([&] { b.bus.load<uint32_t>(0x2000); });
    CHECK(f.kind == MemFault::Kind::LoadAccess);
    CHECK(f.addr == 0x2000);
    f = fault_of([&] { b.bus.store<uint16_t>(0x10FF, 1); }); // crosses the end of the region
    CHECK(f.kind == MemFault::Kind::StoreAccess);
    CHECK(f.addr == 0x10FF);
    b.ram.set_read_only();
    f = fault_of([&] { b.bus.store<uint32_t>(0x1000, 1); });
    CHECK(f.kind == MemFault::Kind::StoreAccess);
}

TEST_CASE("a MemFault becomes the RISC-V trap of the same access", "[mem][isa]") {
    CHECK(trap_of({MemFault::Kind::LoadAccess, 8}).cause == TrapCause::LoadAccessFault);
    CHECK(trap_of({MemFault::Kind::LoadMisaligned, 8}).cause == TrapCause::LoadMisaligned);
    CHECK(trap_of({MemFault::Kind::StoreAccess, 8}).cause == TrapCause::StoreAccessFault);
    CHECK(trap_of({MemFault::Kind::StoreMisaligned, 8}).cause == TrapCause::StoreMisaligned);
    CHECK(trap_of({MemFault::Kind::StoreMisaligned, 8}).tval == 8);
}

TEST_CASE("a RAM's decode cache is one per RAM and forgets what a write covers", "[mem][core]") {
    Ram ram("l2", 0x40);
    CHECK(ram.code_observer() == nullptr);
    DecodeCache& cache = DecodeCache::of(ram);
    CHECK(&DecodeCache::of(ram) == &cache); // every core fetching here shares it
    for (unsigned i = 0; i < 0x20; ++i)
        cache.slots()[i].exec = nop;
    // A 32-bit instruction at 6 overlaps byte 8: bytes [8, 12) clear the slots at 6, 8 and 10.
    std::array<uint8_t, 4> bytes{};
    ram.write_block(8, bytes);
    CHECK(cache.slots()[2].exec == nop);
    CHECK(cache.slots()[3].exec == nullptr);
    CHECK(cache.slots()[4].exec == nullptr);
    CHECK(cache.slots()[5].exec == nullptr);
    CHECK(cache.slots()[6].exec == nop);
}
