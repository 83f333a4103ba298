#pragma once
// One initiator's view of the memory map (the FC's, later each cluster core's):
// an ordered list of regions, RAM reached on an inline fast path, devices on a
// slow path. Latencies are added to the initiator's cycle counter.
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "sim/core/trap.h"
#include "sim/engine/clock_domain.h"
#include "sim/mem/device.h"
#include "sim/mem/ram.h"
#include "sim/mem/run_control.h"

namespace gap8 {

/// Accesses seen by one region of one bus.
struct AccessStats {
    uint64_t loads = 0;
    uint64_t stores = 0;
    uint64_t load_stall_cycles = 0;  ///< latency the region added to loads
    uint64_t store_stall_cycles = 0; ///< and to stores
    uint64_t misaligned = 0;         ///< accesses split in two
};

/// What a region is; Bus::add() turns it into a Region with counters.
struct RegionSpec {
    std::string name;
    uint32_t base = 0;
    uint32_t size = 0;
    uint32_t latency_cycles = 0;
    Ram* ram = nullptr;        ///< either a RAM (offset 0 at base) ...
    Device* device = nullptr;  ///< ... or a device
    bool external = false;     ///< counts as "external" memory in the perf counters (events 12-15)
    bool cached_fetch = false; ///< instruction fetches go through the instruction cache
};

struct Region : RegionSpec {
    AccessStats stats;
};

/// The initiator whose requests this bus serves.
struct BusClient {
    uint64_t* cycles = nullptr;      ///< its cycle counter: latencies are added here
    uint64_t* cycle_limit = nullptr; ///< set to 0 to end its run loop (halt)
    const ClockDomain* domain = nullptr;
    uint32_t id = 0;
};

class Bus {
  public:
    Bus(BusClient client, RunControl& run);

    void set_client(BusClient client) { client_ = client; }
    /// Adds a region; later regions never shadow earlier ones (first match wins).
    Region& add(RegionSpec spec);
    /// Finds the region holding [addr, addr + size), or nullptr.
    Region* find(uint32_t addr, uint32_t size = 1);
    std::vector<Region>& regions() { return regions_; }

    /// A store to `addr` ends the run with exit code value >> 1 (RISC-V HTIF tohost).
    void watch_tohost(uint32_t addr);

    template <typename T>
    uint32_t load(uint32_t addr) {
        Region& r = regions_[slot_[addr >> 24]];
        uint32_t off = addr - r.base;
        if (off < r.size && off + sizeof(T) <= r.size && (addr & (sizeof(T) - 1)) == 0) [[likely]] {
            ++r.stats.loads;
            r.stats.load_stall_cycles += r.latency_cycles;
            *client_.cycles += r.latency_cycles;
            T v;
            std::memcpy(&v, r.ram->data() + off, sizeof(T));
            return v;
        }
        return load_slow(addr, sizeof(T));
    }

    template <typename T>
    void store(uint32_t addr, uint32_t value) {
        Region& r = regions_[slot_[addr >> 24]];
        uint32_t off = addr - r.base;
        if (off < r.size && off + sizeof(T) <= r.size && (addr & (sizeof(T) - 1)) == 0 &&
            r.ram->page_flags(off) == 0) [[likely]] {
            ++r.stats.stores;
            r.stats.store_stall_cycles += r.latency_cycles;
            *client_.cycles += r.latency_cycles;
            T v = static_cast<T>(value);
            std::memcpy(r.ram->data() + off, &v, sizeof(T));
            return;
        }
        store_slow(addr, sizeof(T), value);
    }

    /// Debug access (loader, signature dump, tests): no timing, no side effects on
    /// devices, false if unmapped.
    bool peek(uint32_t addr, uint32_t size, uint32_t& value);
    bool poke(uint32_t addr, uint32_t size, uint32_t value);

  private:
    uint32_t load_slow(uint32_t addr, uint32_t size);
    void store_slow(uint32_t addr, uint32_t size, uint32_t value);
    /// Counts a slow-path RAM access and adds its latency (two accesses if it crosses a word).
    void charge_ram(Region& r, uint32_t addr, uint32_t size, uint64_t& accesses, uint64_t& stall_cycles);
    uint32_t ram_read(Region& r, uint32_t off, uint32_t size);
    void ram_write(Region& r, uint32_t off, uint32_t size, uint32_t value);
    bool device_access(Region& r, uint32_t addr, uint32_t size, uint32_t& value, bool is_write);
    void rebuild_slots();

    BusClient client_;
    RunControl& run_;
    std::vector<Region> regions_; ///< [0] is an empty sentinel
    /// Top address byte -> the first RAM region there, or 0 (the empty sentinel): the fast paths
    /// need no "is it RAM" check, a device region never sits in a slot.
    std::array<uint16_t, 256> slot_{};
    std::optional<uint32_t> tohost_;
};

} // namespace gap8
