#include "sim/mem/bus.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8 {

Bus::Bus(BusClient client, RunControl& run) : client_(client), run_(run) {
    regions_.push_back(Region{RegionSpec{.name = "<unmapped>"}, AccessStats{}});
}

Region& Bus::add(RegionSpec spec) {
    if (spec.size == 0) throw std::invalid_argument("region " + spec.name + " has size 0");
    if (spec.bridge && spec.latency_cycles)
        throw std::invalid_argument("region " + spec.name + ": a bridged region's latency is the bridge's");
    if (spec.bridge && spec.tcdm)
        throw std::invalid_argument("region " + spec.name + ": tcdm or bridge, not both");
    const bool timed = spec.tcdm || spec.bridge;
    regions_.push_back(Region{std::move(spec), AccessStats{}, timed});
    rebuild_slots();
    return regions_.back();
}

void Bus::rebuild_slots() {
    slot_.fill(0);
    for (uint32_t top = 0; top < 256; ++top) {
        for (uint16_t i = 1; i < regions_.size(); ++i) {
            const Region& r = regions_[i];
            uint64_t lo = static_cast<uint64_t>(top) << 24, hi = lo + (1u << 24);
            if (r.ram && !r.watched && r.base < hi && uint64_t(r.base) + r.size > lo) {
                slot_[top] = i;
                break;
            }
        }
    }
}

void Bus::set_watcher(AccessWatcher* watcher, const std::vector<const Ram*>& rams) {
    watcher_ = watcher;
    for (Region& r : regions_)
        r.watched = watcher && r.ram && std::find(rams.begin(), rams.end(), r.ram) != rams.end();
    rebuild_slots();
}

Region* Bus::find(uint32_t addr, uint32_t size) {
    for (size_t i = 1; i < regions_.size(); ++i) {
        Region& r = regions_[i];
        uint32_t off = addr - r.base;
        if (off < r.size && uint64_t(off) + size <= r.size) return &r;
    }
    return nullptr;
}

void Bus::watch_tohost(uint32_t addr) {
    Region* r = find(addr, 4);
    // The loader checks it first and names the file (platform/gap8/load_image.cpp).
    if (!r || !r->ram)
        throw std::invalid_argument(fmt::format("tohost at 0x{:08x} is not in a RAM of this bus", addr));
    r->ram->watch(addr - r->base);
    tohost_ = addr;
}

uint32_t Bus::ram_read(Region& r, uint32_t off, uint32_t size) {
    uint32_t v = 0;
    std::memcpy(&v, r.ram->data() + off, size); // little-endian host
    return v;
}

void Bus::ram_write(Region& r, uint32_t off, uint32_t size, uint32_t value) {
    std::memcpy(r.ram->data() + off, &value, size);
    if (r.ram->page_flags(off) & Ram::kHasCode || r.ram->page_flags(off + size - 1) & Ram::kHasCode)
        r.ram->invalidate_code(off, size);
}

void Bus::device_access(Region& r, uint32_t addr, uint32_t size, uint32_t& value, bool is_write) {
    uint32_t latency = r.latency_cycles;
    uint64_t port_wait = 0;
    if (r.bridge) { // the round trip through the bridge, from the instruction's last cycle
        const uint64_t q = *client_.cycles - 1;
        const SocBridge::Timing t = r.bridge->request(q, size, r.soc_latency_cycles);
        latency = static_cast<uint32_t>(t.done_cycle - q);
        port_wait = t.port_wait_cycles;
    }
    r.stats.port_wait_cycles += port_wait;
    MemRequest req{.addr = addr,
                   .offset = addr - r.base,
                   .size = size,
                   .data = value,
                   .is_write = is_write,
                   .latency_cycles = latency,
                   .time_ps = client_.domain ? client_.domain->time_of_cycle(*client_.cycles) : 0,
                   .initiator = client_.id};
    if (!r.device->access(req)) {
        const MemFault::Kind kind = is_write ? MemFault::Kind::StoreAccess : MemFault::Kind::LoadAccess;
        throw MemFault{kind, addr, req.refusal ? std::string(req.refusal) : std::string()};
    }
    if (req.wait || req.yield || client_.yield_on_device || r.yields) {
        client_.clock->request_stop(req.wait ? CoreClock::kWait | CoreClock::kYield : CoreClock::kYield);
    }
    if (req.wait) { // the device delivers the value when it wakes the initiator
        ++(is_write ? r.stats.stores : r.stats.loads);
        return;
    }
    *client_.cycles += req.latency_cycles;
    if (is_write) {
        ++r.stats.stores;
        r.stats.store_stall_cycles += req.latency_cycles;
    } else {
        ++r.stats.loads;
        r.stats.load_stall_cycles += req.latency_cycles;
        value = req.data;
    }
    if (run_.halted) client_.clock->request_stop(CoreClock::kHalt);
}

// RI5CY's LSU splits an access in two bus transactions only when it crosses a
// word boundary; the second one costs one more cycle plus the region's latency
// again (gap8.md B1). A halfword at byte 1 of a word is one access.
namespace {
bool crosses_word(uint32_t addr, uint32_t size) { return (addr & 3) + size > 4; }
} // namespace

void Bus::charge_ram(Region& r, uint32_t addr, uint32_t size, uint64_t& accesses, uint64_t& stall_cycles) {
    uint32_t extra = r.latency_cycles;
    ++accesses;
    if (crosses_word(addr, size)) {
        extra += 1 + r.latency_cycles;
        ++accesses;
        ++r.stats.misaligned;
    }
    stall_cycles += extra;
    *client_.cycles += extra;
    if (r.timed) {
        uint32_t off = addr - r.base;
        book(r, off, size, stall_cycles);
        if (crosses_word(addr, size)) book(r, (off | 3) + 1, size, stall_cycles);
    }
}

uint32_t Bus::load_slow(uint32_t addr, uint32_t size) {
    Region* r = find(addr, size);
    if (!r) throw MemFault{MemFault::Kind::LoadAccess, addr};
    bool misaligned = (addr & (size - 1)) != 0;
    if (r->device) {
        if (misaligned)
            throw MemFault{MemFault::Kind::LoadMisaligned, addr}; // peripherals take aligned accesses only
        uint32_t v = 0;
        device_access(*r, addr, size, v, false);
        return v;
    }
    charge_ram(*r, addr, size, r->stats.loads, r->stats.load_stall_cycles);
    if (r->watched) watcher_->on_access(*this, *r->ram, addr - r->base, size, false);
    return ram_read(*r, addr - r->base, size);
}

void Bus::store_slow(uint32_t addr, uint32_t size, uint32_t value) {
    Region* r = find(addr, size);
    if (!r) throw MemFault{MemFault::Kind::StoreAccess, addr};
    bool misaligned = (addr & (size - 1)) != 0;
    if (r->device) {
        if (misaligned) throw MemFault{MemFault::Kind::StoreMisaligned, addr};
        device_access(*r, addr, size, value, true);
        return;
    }
    if (r->ram->read_only())
        throw MemFault{MemFault::Kind::StoreAccess, addr,
                       fmt::format("is in {}, which is read-only", r->name)};
    charge_ram(*r, addr, size, r->stats.stores, r->stats.store_stall_cycles);
    ram_write(*r, addr - r->base, size, value);
    if (r->watched) watcher_->on_access(*this, *r->ram, addr - r->base, size, true);
    if (tohost_ && addr == *tohost_ && size == 4 && value != 0) {
        run_.halt(static_cast<int32_t>(value >> 1), "tohost");
        client_.clock->request_stop(CoreClock::kHalt);
    }
}

bool Bus::peek(uint32_t addr, uint32_t size, uint32_t& value) {
    Region* r = find(addr, size);
    if (!r || !r->ram) return false;
    value = ram_read(*r, addr - r->base, size);
    return true;
}

bool Bus::poke(uint32_t addr, uint32_t size, uint32_t value) {
    Region* r = find(addr, size);
    if (!r || !r->ram) return false;
    std::memcpy(r->ram->data() + (addr - r->base), &value, size);
    r->ram->invalidate_code(addr - r->base, size);
    return true;
}

} // namespace gap8
