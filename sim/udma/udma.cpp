// The uDMA's registers and its HyperBus transfers (the model is described in udma.h).
#include "sim/udma/udma.h"

#include <algorithm>
#include <span>
#include <stdexcept>

#include <fmt/format.h>
#include <gap8/regs.h>

#include "sim/udma/hyper_timing.h"

namespace gap8 {
namespace {

constexpr uint32_t kHyperBase = GAP8_UDMA_CHANNEL_OFFSET(GAP8_UDMA_CHANNEL_HYPER);
constexpr uint32_t kHyperCgBit = 1u << GAP8_UDMA_CHANNEL_HYPER;
constexpr const char* kDirName[2] = {"RX (L3 -> L2)", "TX (L2 -> L3)"};

void check_param(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(fmt::format("periph.udma / periph.hyperram: {}", what));
}

/// A 32-bit register: a write stores, a read returns.
void read_write(MemRequest& r, uint32_t& reg) {
    if (r.is_write)
        reg = r.data;
    else
        r.data = reg;
}

} // namespace

Udma::Udma(Engine& engine, const ClockDomain& soc_domain, const UdmaHyperParams& params, Ram& l2,
           uint32_t l2_base, RaiseSocEvent raise)
    : engine_(engine), domain_(soc_domain), params_(params), l2_(l2), l2_base_(l2_base),
      raise_(std::move(raise)), l3_(params.l3_size_bytes) {
    check_param(params.bus_clock_divider >= 1, "bus_clock_divider must be >= 1");
    check_param(params.bytes_per_bus_clock >= 1, "bytes_per_bus_clock must be >= 1");
    check_param(params.max_cs_low_ns >= 1, "max_cs_low_ns must be >= 1");
}

bool Udma::access(MemRequest& r) {
    if (r.size != 4) {
        r.refusal = "is a uDMA register: 32-bit accesses only";
        return false;
    }
    const uint64_t cycle = domain_.cycle_at(r.time_ps);
    complete_until(cycle); // what ended by now is visible to this access
    switch (r.offset) {
    case GAP8_UDMA_CG_OFFSET: read_write(r, cg_); return true;
    case GAP8_UDMA_EVTIN_OFFSET: read_write(r, evtin_); return true;
    default: break;
    }
    if (r.offset >= kHyperBase && r.offset < kHyperBase + GAP8_HYPER_REGS_SIZE &&
        hyper_register(r, r.offset - kHyperBase, cycle))
        return true;
    r.refusal = "is a uDMA register the simulator does not model (only the HyperBus channel at 0x180 and "
                "CG/EVTIN at 0x780)";
    return false;
}

bool Udma::hyper_register(MemRequest& r, uint32_t reg, uint64_t cycle) {
    const Dir dir = reg < GAP8_UDMA_TX_SADDR ? kRx : kTx;
    const Transfer* t = oldest(dir);
    switch (reg) {
    case GAP8_UDMA_RX_SADDR:
    case GAP8_UDMA_TX_SADDR:
        if (r.is_write)
            channel_[dir].saddr = r.data;
        else
            r.data = t ? t->l2_addr : 0;
        return true;
    case GAP8_UDMA_RX_SIZE:
    case GAP8_UDMA_TX_SIZE:
        if (r.is_write)
            channel_[dir].size = r.data & GAP8_UDMA_SIZE_MAX;
        else
            r.data = t ? t->size : 0;
        return true;
    case GAP8_UDMA_RX_CFG:
    case GAP8_UDMA_TX_CFG:
        if (r.is_write)
            write_cfg(dir, r.data, r, cycle);
        else
            r.data = read_cfg(dir);
        return true;
    case GAP8_HYPER_EXT_ADDR: read_write(r, ext_addr_); return true;
    case GAP8_HYPER_EXT_CFG: read_write(r, ext_cfg_); return true;
    default:
        if (reg >= GAP8_HYPER_MEM_CFG(0) && reg <= GAP8_HYPER_MEM_CFG(7)) {
            read_write(r, mem_cfg_[(reg - GAP8_HYPER_MEM_CFG(0)) / 4]);
            return true;
        }
        return false; // the reserved words at 0x0C and 0x1C
    }
}

const Udma::Transfer* Udma::oldest(Dir dir) const {
    for (const Transfer& t : queue_)
        if (t.dir == dir) return &t;
    return nullptr;
}

uint32_t Udma::queued(Dir dir) const {
    return static_cast<uint32_t>(
        std::count_if(queue_.begin(), queue_.end(), [dir](const Transfer& t) { return t.dir == dir; }));
}

uint32_t Udma::read_cfg(Dir dir) const {
    const uint32_t n = queued(dir);
    return (n >= 1 ? GAP8_UDMA_CFG_EN : 0u) | (n >= 2 ? GAP8_UDMA_CFG_PENDING : 0u);
}

void Udma::write_cfg(Dir dir, uint32_t value, MemRequest& r, uint64_t cycle) {
    const char* d = kDirName[dir];
    if (value & GAP8_UDMA_CFG_CLR)
        throw DeviceError("udma", fmt::format("HyperBus {}: CFG 0x{:x} sets CLR (stop and clear), which the "
                                              "simulator does not model",
                                              d, value));
    if (value & GAP8_UDMA_CFG_CONTINUOUS)
        throw DeviceError("udma", fmt::format("HyperBus {}: CFG 0x{:x} sets continuous mode, which the "
                                              "simulator does not model",
                                              d, value));
    if (!(value & GAP8_UDMA_CFG_EN)) return;
    enqueue(dir, cycle);
    r.yield = true; // the scheduler must see the end event the transfer scheduled
}

void Udma::enqueue(Dir dir, uint64_t cycle) {
    const char* d = kDirName[dir];
    const ChannelRegs& ch = channel_[dir];
    if (!(cg_ & kHyperCgBit))
        throw DeviceError("udma", fmt::format("HyperBus {}: transfer queued while the channel is clock-gated "
                                              "(set bit {} of the uDMA CG register, offset 0x{:x}, first)",
                                              d, GAP8_UDMA_CHANNEL_HYPER, GAP8_UDMA_CG_OFFSET));
    if (queued(dir) >= 2)
        throw DeviceError("udma",
                          fmt::format("HyperBus {}: a third transfer queued while two are pending "
                                      "(the uDMA queues 2 per channel; wait for CFG.PENDING to clear)",
                                      d));
    if (ch.size == 0) throw DeviceError("udma", fmt::format("HyperBus {}: transfer of SIZE 0", d));
    if (ext_addr_ & GAP8_HYPER_EXT_ADDR_REG_ACCESS)
        throw DeviceError("udma", fmt::format("HyperBus {}: EXT_ADDR 0x{:08x} selects the HyperRAM register "
                                              "space, which the simulator does not model",
                                              d, ext_addr_));
    const uint64_t l2_off = uint64_t{ch.saddr} - l2_base_;
    if (ch.saddr < l2_base_ || l2_off + ch.size > l2_.size_bytes())
        throw DeviceError("udma",
                          fmt::format("HyperBus {}: L2 range 0x{:08x} + {} bytes is outside L2 (0x{:08x}, {} "
                                      "bytes); the uDMA reaches only L2",
                                      d, ch.saddr, ch.size, l2_base_, l2_.size_bytes()));
    if (!l3_.contains(ext_addr_, ch.size))
        throw DeviceError("udma", fmt::format("HyperBus {}: L3 range 0x{:08x} + {} bytes is outside the "
                                              "HyperRAM (0x0, {} bytes)",
                                              d, ext_addr_, ch.size, l3_.size_bytes()));
    if (hyper_max_burst_bytes(params_, domain_.frequency_hz()) == 0)
        throw DeviceError("udma", fmt::format("HyperBus {}: {}", d,
                                              "the SoC clock is too slow for a HyperRAM burst within tCSM "
                                              "(periph.hyperram.max_cs_low_ns)"));
    queue_.push_back(
        {.dir = dir, .l2_addr = ch.saddr, .l3_addr = ext_addr_, .size = ch.size, .queued_cycle = cycle});
    if (queue_.size() == 1) {
        busy_since_cycle_ = cycle;
        start_front(cycle);
    }
}

void Udma::start_front(uint64_t cycle) {
    Transfer& t = queue_.front();
    const HyperTransferTiming timing = hyper_transfer_timing(params_, domain_.frequency_hz(), t.size);
    t.start_cycle = std::max(cycle, t.queued_cycle);
    t.end_cycle = t.start_cycle + timing.cycles;
    t.bursts = timing.bursts;
    engine_.schedule_at_cycle(end_event_, domain_, t.end_cycle);
}

void Udma::complete_until(uint64_t cycle) {
    while (!queue_.empty() && queue_.front().end_cycle <= cycle)
        finish_front();
}

void Udma::finish_front() {
    const Transfer t = queue_.front();
    queue_.pop_front();
    const uint32_t l2_off = t.l2_addr - l2_base_;
    if (t.dir == kRx) {
        l2_.write_block(l2_off, std::span<const uint8_t>(l3_.data() + t.l3_addr, t.size));
        stats_.rx_bytes += t.size;
        ++stats_.rx_transfers;
    } else {
        l3_.write(t.l3_addr, std::span<const uint8_t>(l2_.data() + l2_off, t.size));
        stats_.tx_bytes += t.size;
        ++stats_.tx_transfers;
    }
    ++stats_.transfers;
    if (transfer_observer_) transfer_observer_(t.start_cycle, t.end_cycle, t.size, t.dir == kRx);
    stats_.bursts += t.bursts;
    raise_(t.dir == kRx ? GAP8_SOC_EVENT_HYPER_RX : GAP8_SOC_EVENT_HYPER_TX, t.end_cycle);
    if (queue_.empty()) {
        stats_.busy_cycles += t.end_cycle - busy_since_cycle_;
        engine_.cancel(end_event_);
    } else {
        start_front(t.end_cycle);
    }
}

void Udma::on_end() {
    if (!queue_.empty()) complete_until(queue_.front().end_cycle);
}

uint64_t Udma::busy_cycles(TimePs at) const {
    if (queue_.empty()) return stats_.busy_cycles;
    const uint64_t now = domain_.cycle_at(at == kTimeNever ? engine_.now() : at);
    const uint64_t until = std::min(now, queue_.front().end_cycle); // the front is the one on the bus
    return stats_.busy_cycles + (until > busy_since_cycle_ ? until - busy_since_cycle_ : 0);
}

} // namespace gap8
