#pragma once
// One initiator's view of the memory map (the FC's, later each cluster core's):
// an ordered list of regions, RAM reached on an inline fast path, devices on a
// slow path. Latencies are added to the initiator's cycle counter; a refused access
// throws MemFault.
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "sim/engine/clock_domain.h"
#include "sim/engine/run_control.h"
#include "sim/mem/core_clock.h"
#include "sim/mem/device.h"
#include "sim/mem/mem_fault.h"
#include "sim/mem/ram.h"
#include "sim/mem/soc_bridge.h"
#include "sim/mem/tcdm.h"

namespace gap8 {

/// Accesses seen by one region of one bus.
struct AccessStats {
    uint64_t loads = 0;
    uint64_t stores = 0;
    uint64_t load_stall_cycles = 0;  ///< latency the region added to loads
    uint64_t store_stall_cycles = 0; ///< and to stores
    uint64_t misaligned = 0;         ///< accesses split in two
    uint64_t contention_cycles = 0;  ///< waits for a TCDM bank another requester had (part of the stalls)
    uint64_t port_wait_cycles =
        0; ///< waits for the cluster's SoC bridge another request held (part of the stalls)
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
    Tcdm* tcdm = nullptr;      ///< the RAM is banked: accesses book a bank cycle (offset 0 at base)
    /// The region is in another clock domain, reached through this bridge: an access costs what the
    /// bridge says (soc_bridge.h) for a target of `soc_latency_cycles`, not `latency_cycles`.
    SocBridge* bridge = nullptr;
    uint32_t soc_latency_cycles = 0;
    bool yields = false; ///< a device access here ends the initiator's run loop (BusClient::yield_on_device)
};

struct Region : RegionSpec {
    AccessStats stats;
    bool timed = false;   ///< tcdm or bridge: the access books a resource (one branch on the fast path)
    bool watched = false; ///< its RAM is watched (Bus::set_watcher): no slot, every access on the slow path
};

class Bus;

/// Sees a bus's loads and stores to the RAMs it watches (a debugger's watchpoints). Called on the slow
/// path after the access, which has cost what it costs on the fast path.
class AccessWatcher {
  public:
    virtual ~AccessWatcher() = default;
    virtual void on_access(const Bus& bus, const Ram& ram, uint32_t offset, uint32_t size, bool is_write) = 0;
};

/// The initiator whose requests this bus serves.
struct BusClient {
    uint64_t* cycles = nullptr; ///< its cycle counter: latencies are added here
    CoreClock* clock = nullptr; ///< how a device stops its run loop
    const ClockDomain* domain = nullptr;
    uint32_t id = 0;
    /// Every device access ends the run loop after the instruction, so that the scheduler
    /// sees at once what the access started (cluster cores).
    bool yield_on_device = false;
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
    const std::vector<Region>& regions() const { return regions_; }

    /// Every access to a region of one of `rams` goes to `watcher` from now on (nullptr, or no RAMs: none).
    /// Those regions leave the fast path's slots while watched, so nothing else pays for the watch.
    void set_watcher(AccessWatcher* watcher, const std::vector<const Ram*>& rams);

    /// A store to `addr` ends the run with exit code value >> 1 (RISC-V HTIF tohost).
    void watch_tohost(uint32_t addr);

    /// load<T>()'s fast path for an untimed RAM (no TCDM bank, no bridge), with nothing that calls out, so
    /// that a caller can keep it inline and go to load<T>() only when it returns false (it then changed
    /// nothing).
    template <typename T>
    bool try_load(uint32_t addr, uint32_t& value) {
        Region& r = regions_[slot_[addr >> 24]];
        uint32_t off = addr - r.base;
        if (off < r.size && off + sizeof(T) <= r.size && (addr & (sizeof(T) - 1)) == 0 && !r.timed)
            [[likely]] {
            ++r.stats.loads;
            r.stats.load_stall_cycles += r.latency_cycles;
            *client_.cycles += r.latency_cycles;
            T v;
            std::memcpy(&v, r.ram->data() + off, sizeof(T));
            value = v;
            return true;
        }
        return false;
    }
    /// The same for store<T>().
    template <typename T>
    bool try_store(uint32_t addr, uint32_t value) {
        Region& r = regions_[slot_[addr >> 24]];
        uint32_t off = addr - r.base;
        if (off < r.size && off + sizeof(T) <= r.size && (addr & (sizeof(T) - 1)) == 0 && !r.timed &&
            r.ram->page_flags(off) == 0) [[likely]] {
            ++r.stats.stores;
            r.stats.store_stall_cycles += r.latency_cycles;
            *client_.cycles += r.latency_cycles;
            T v = static_cast<T>(value);
            std::memcpy(r.ram->data() + off, &v, sizeof(T));
            return true;
        }
        return false;
    }

    template <typename T>
    uint32_t load(uint32_t addr) {
        Region& r = regions_[slot_[addr >> 24]];
        uint32_t off = addr - r.base;
        if (off < r.size && off + sizeof(T) <= r.size && (addr & (sizeof(T) - 1)) == 0) [[likely]] {
            ++r.stats.loads;
            r.stats.load_stall_cycles += r.latency_cycles;
            *client_.cycles += r.latency_cycles;
            if (r.timed) [[unlikely]]
                book(r, off, sizeof(T), r.stats.load_stall_cycles);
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
            if (r.timed) [[unlikely]]
                book(r, off, sizeof(T), r.stats.store_stall_cycles);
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
    /// Books what an access made in the instruction's last cycle needs: a TCDM bank (a conflict
    /// stalls) or a crossing of the SoC bridge (the core waits for the response).
    void book(Region& r, uint32_t off, uint32_t size, uint64_t& stall_cycles) {
        if (r.bridge) {
            cross_bridge(r, size, stall_cycles);
            return;
        }
        const uint64_t want = *client_.cycles - 1;
        const uint64_t served = r.tcdm->access(off, want);
        if (served == want) [[likely]]
            return;
        const uint64_t wait = served - want;
        *client_.cycles += wait;
        stall_cycles += wait;
        r.stats.contention_cycles += wait;
    }
    /// The request leaves in the instruction's last cycle q and the core resumes the cycle after the
    /// response is back: done - q cycles more than the instruction's own.
    void cross_bridge(Region& r, uint32_t size, uint64_t& stall_cycles) {
        const uint64_t q = *client_.cycles - 1;
        const SocBridge::Timing t = r.bridge->request(q, size, r.soc_latency_cycles);
        const uint64_t wait = t.done_cycle - q;
        *client_.cycles += wait;
        stall_cycles += wait;
        r.stats.port_wait_cycles += t.port_wait_cycles;
    }
    uint32_t load_slow(uint32_t addr, uint32_t size);
    void store_slow(uint32_t addr, uint32_t size, uint32_t value);
    /// Counts a slow-path RAM access and adds its latency (two accesses if it crosses a word).
    void charge_ram(Region& r, uint32_t addr, uint32_t size, uint64_t& accesses, uint64_t& stall_cycles);
    uint32_t ram_read(Region& r, uint32_t off, uint32_t size);
    void ram_write(Region& r, uint32_t off, uint32_t size, uint32_t value);
    /// Serves a device access; throws MemFault (with the device's reason, if it gives one) if it refuses.
    void device_access(Region& r, uint32_t addr, uint32_t size, uint32_t& value, bool is_write);
    void rebuild_slots();

    BusClient client_;
    RunControl& run_;
    std::vector<Region> regions_; ///< [0] is an empty sentinel
    /// Top address byte -> the first RAM region there, or 0 (the empty sentinel): the fast paths
    /// need no "is it RAM" check, a device region never sits in a slot.
    std::array<uint16_t, 256> slot_{};
    std::optional<uint32_t> tohost_;
    AccessWatcher* watcher_ = nullptr;
};

} // namespace gap8
