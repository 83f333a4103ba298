// The seams between the memory layer and the core layer (sim/README.md): the bus reports a refused
// access as a MemFault that the core maps to its trap, and a RAM's decode cache lives in the core layer.
#include <array>
#include <cstdint>
#include <fstream>
#include <span>
#include <string>
#include <unistd.h>
#include <vector>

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
    CHECK(f.reason.empty());                                 // nothing there: the message says "not mapped"
    f = fault_of([&] { b.bus.store<uint16_t>(0x10FF, 1); }); // crosses the end of the region
    CHECK(f.kind == MemFault::Kind::StoreAccess);
    CHECK(f.addr == 0x10FF);
    b.ram.set_read_only();
    f = fault_of([&] { b.bus.store<uint32_t>(0x1000, 1); });
    CHECK(f.kind == MemFault::Kind::StoreAccess);
    CHECK(f.reason == "is in ram, which is read-only"); // mapped: the message must not say "not mapped"
    CHECK(b.bus.load<uint32_t>(0x1000) == 0);           // reads still work
}

TEST_CASE("a device's refusal reaches the MemFault with the device's reason", "[mem]") {
    struct Refuser : Device {
        std::string_view name() const override { return "refuser"; }
        bool access(MemRequest& r) override {
            if (r.offset == 4) r.refusal = "is a register of a core that does not exist";
            return false;
        }
    } dev;
    OneRamBus b;
    b.bus.add(RegionSpec{.name = "dev", .base = 0x3000, .size = 0x10, .device = &dev});
    MemFault f = fault_of([&] { b.bus.store<uint32_t>(0x3004, 1); });
    CHECK(f.kind == MemFault::Kind::StoreAccess);
    CHECK(f.addr == 0x3004);
    CHECK(f.reason == "is a register of a core that does not exist");
    f = fault_of([&] { b.bus.load<uint32_t>(0x3008); });
    CHECK(f.kind == MemFault::Kind::LoadAccess);
    CHECK(f.reason.empty());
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
    for (unsigned i = 0; i < 0x20; ++i) {   // as the core decodes: the slot, and the RAM's page marked
        cache.slots()[i].exec = nop;
        ram.mark_code(2 * i);
    }
    // A 32-bit instruction at 6 overlaps byte 8: bytes [8, 12) clear the slots at 6, 8 and 10.
    std::array<uint8_t, 4> bytes{};
    ram.write_block(8, bytes);
    CHECK(cache.slots()[2].exec == nop);
    CHECK(cache.slots()[3].exec == nullptr);
    CHECK(cache.slots()[4].exec == nullptr);
    CHECK(cache.slots()[5].exec == nullptr);
    CHECK(cache.slots()[6].exec == nop);
}

TEST_CASE("a RAM writes nothing for an empty block or fill (a segment with no file bytes)", "[mem]") {
    // An empty span's data() is null: memcpy(dst, nullptr, 0) is undefined behaviour, which the sanitizer
    // run (UBSan, nonnull-attribute) reports; write_block must not call it.
    Ram ram("l2", 0x10);
    ram.fill(0, 0x10, 0xAB);
    ram.write_block(0x10, std::span<const uint8_t>{}); // at the very end, too
    ram.write_block(0, std::span<const uint8_t>{});
    ram.fill(0x10, 0, 0);
    ram.fill(4, 0, 0);
    for (uint32_t i = 0; i < 0x10; ++i)
        CHECK(ram.data()[i] == 0xAB);
}

namespace {
/// This process's resident memory, KiB (Linux: /proc/self/statm, in pages).
long resident_kib() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}
} // namespace

TEST_CASE("a decode cache costs host memory only where code is decoded", "[mem][core]") {
    // 16 MiB of RAM: 256 MiB of slots, if they were allocated up front.
    constexpr uint32_t kRamBytes = 16u << 20;
    Ram ram("l2", kRamBytes);
    const long before = resident_kib(); // the RAM's own bytes are counted already
    DecodeCache& cache = DecodeCache::of(ram);
    Decoded* slots = cache.slots();
    CHECK(slots[kRamBytes / 2].exec == nullptr); // every slot, up to the last, reads as not decoded
    CHECK(slots[12345].exec == nullptr);
    auto decode = [&](uint32_t offset) { // what the core does at its first fetch there
        slots[offset / 2].exec = nop;
        ram.mark_code(offset);
    };
    for (uint32_t off = 0; off < 0x400; off += 4) { // two code areas of 1 KiB, far apart
        decode(0x1000 + off);
        decode((kRamBytes >> 1) + off);
    }
    // Stores and DMA into data (never decoded) touch no slot; code they cover is forgotten.
    std::vector<uint8_t> data(1u << 20, 0x5A);
    ram.write_block(4u << 20, data);
    ram.fill(0x2000, 0x100000, 0);
    ram.invalidate_code(0x1008, 8); // slots 0x1006..0x100e: a 32-bit instruction at 0x1006 would overlap
    CHECK(slots[0x1004 / 2].exec == nop);
    CHECK(slots[0x1008 / 2].exec == nullptr);
    CHECK(slots[0x100c / 2].exec == nullptr);
    CHECK(slots[0x1010 / 2].exec == nop);
    CHECK(resident_kib() - before < 16384); // up front: 262,144 KiB; this test touches ~1.1 MiB (its data)
}
