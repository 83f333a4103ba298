#pragma once
// The uDMA (gap8.md A3, A9) as the FC sees it at 0x1A102000: its HyperBus channel (uDMA channel 3,
// registers at 0x180), which moves bytes between L2 and the HyperRAM (L3, l3_memory.h), and the
// global clock-gating register. Register layout: <gap8/regs.h> (GAP8_UDMA_*, GAP8_HYPER_*).
//
// Programming model (GAP8's uDMA v2 channel, gap_sdk archi / NuttX gap8.h):
//   * RX (L3 -> L2) at 0x00, TX (L2 -> L3) at 0x10: SADDR (the L2 address), SIZE (bytes, 17 bits,
//     1 .. 0x1FFFF), CFG. Writing CFG with EN queues a transfer of the SADDR, SIZE and EXT_ADDR written
//     before. A channel holds two: the one on the bus and one waiting (the "pending"/shadow slot);
//     a third is a device error. Reading CFG gives EN while the channel has a transfer, PENDING
//     while it has two; SADDR and SIZE read the channel's oldest transfer's, 0 when it has none.
//   * EXT_ADDR (0x20): the L3 byte address of the next transfer (bit 31, register space, and
//     HyperFlash on chip select 1 are not modelled). EXT_CFG and MEM_CFG0..7 (0x24..0x44) are stored
//     and read back; the timing comes from the configuration, not from them.
//   * CG (0x780): the uDMA's per-channel clock enables; bit 3 (HyperBus) must be set before a
//     transfer is queued (the driver's init does it; on silicon a gated channel never runs). EVTIN
//     (0x784) is stored.
//   * A transfer outside L2 (SADDR .. + SIZE) or outside L3 (EXT_ADDR .. + SIZE), SIZE 0, CLR,
//     continuous mode, EXT_ADDR bit 31 or a gated channel are device errors (DeviceError "udma": the
//     FC stops, exit 3, with the reason). Other channels' registers refuse the access (a bus fault).
//
// Timing (SoC = FC cycles, the uDMA's clock): RX and TX share the one HyperBus; transfers use it one
// after the other in the order they were queued. A transfer starts at s = max(its EN write, the end
// of the one before) and ends at s + hyper_transfer_timing(...).cycles (hyper_timing.h: setup
// latency, then bursts of command/address + latency + data at bytes_per_bus_clock per bus clock,
// bursts cut to tCSM). Its bytes are copied at the end, straight into L2's or L3's bytes (L2 port
// contention with the cores is not modelled), and then SoC event 6 (RX) or 7 (TX) is raised:
// the SoC wires it to the FC's event unit (line 27, the SoC-event line; its FIFO is not modelled).
// One engine event, at the end of the transfer on the bus; nothing is scheduled when idle. A
// register access at or after an end first completes that transfer, so the FC polling CFG sees it
// done exactly at its end cycle.
#include <cstdint>
#include <deque>
#include <functional>
#include <string_view>

#include "sim/engine/clock_domain.h"
#include "sim/engine/engine.h"
#include "sim/engine/event.h"
#include "sim/mem/device.h"
#include "sim/mem/ram.h"
#include "sim/udma/l3_memory.h"
#include "sim/udma/udma_params.h"

namespace gap8 {

struct UdmaHyperStats {
    uint64_t rx_bytes = 0; ///< L3 -> L2, of completed transfers
    uint64_t tx_bytes = 0; ///< L2 -> L3
    uint64_t rx_transfers = 0;
    uint64_t tx_transfers = 0;
    uint64_t transfers = 0;   ///< both directions
    uint64_t bursts = 0;      ///< chip-select periods on the HyperBus
    uint64_t busy_cycles = 0; ///< SoC cycles with a transfer on the bus, of the closed busy periods
};

class Udma : public Device {
  public:
    /// Raises SoC event `soc_event` (GAP8_SOC_EVENT_HYPER_RX / _TX) at SoC cycle `cycle`.
    using RaiseSocEvent = std::function<void(uint32_t soc_event, uint64_t cycle)>;

    Udma(Engine& engine, const ClockDomain& soc_domain, const UdmaHyperParams& params, Ram& l2,
         uint32_t l2_base, RaiseSocEvent raise);
    Udma(const Udma&) = delete;
    Udma& operator=(const Udma&) = delete;

    std::string_view name() const override { return "udma"; }
    bool access(MemRequest& request) override;

    /// The HyperRAM behind the channel (the host fills it before boot).
    L3Memory& l3() { return l3_; }
    const L3Memory& l3() const { return l3_; }
    const UdmaHyperStats& stats() const { return stats_; }
    /// A transfer completed: SoC cycles it started and ended at, its bytes, L3 -> L2 (rx) or not (the
    /// timeline). Once per transfer.
    using TransferObserver =
        std::function<void(uint64_t start_cycle, uint64_t end_cycle, uint32_t bytes, bool rx)>;
    void set_transfer_observer(TransferObserver observer) { transfer_observer_ = std::move(observer); }
    /// True if no transfer is queued or on the bus.
    bool idle() const { return queue_.empty(); }
    /// SoC cycles with a transfer on the bus up to `at` (kTimeNever: the engine's now), the open
    /// busy period included.
    uint64_t busy_cycles(TimePs at) const;

  private:
    TransferObserver transfer_observer_;
    enum Dir : uint8_t { kRx = 0, kTx = 1 };
    struct ChannelRegs {
        uint32_t saddr = 0;
        uint32_t size = 0;
    };
    struct Transfer {
        Dir dir = kRx;
        uint32_t l2_addr = 0;
        uint32_t l3_addr = 0;
        uint32_t size = 0;
        uint64_t queued_cycle = 0;
        uint64_t start_cycle = 0;
        uint64_t end_cycle = 0;
        uint32_t bursts = 0;
    };

    bool hyper_register(MemRequest& r, uint32_t reg, uint64_t cycle);
    void write_cfg(Dir dir, uint32_t value, MemRequest& r, uint64_t cycle);
    uint32_t read_cfg(Dir dir) const;
    const Transfer* oldest(Dir dir) const;
    uint32_t queued(Dir dir) const;
    void enqueue(Dir dir, uint64_t cycle);
    void start_front(uint64_t cycle);
    /// Completes, in order, every transfer whose end is at or before `cycle`.
    void complete_until(uint64_t cycle);
    void finish_front();
    void on_end();

    Engine& engine_;
    const ClockDomain& domain_;
    const UdmaHyperParams params_;
    Ram& l2_;
    const uint32_t l2_base_;
    RaiseSocEvent raise_;
    L3Memory l3_;

    ChannelRegs channel_[2];
    uint32_t ext_addr_ = 0;
    uint32_t ext_cfg_ = 0;
    uint32_t mem_cfg_[8] = {};
    uint32_t cg_ = 0;
    uint32_t evtin_ = 0;

    std::deque<Transfer> queue_; ///< in EN order; the front is on the bus
    Event end_event_ = Event::bind<Udma, &Udma::on_end>(this);
    UdmaHyperStats stats_;
    uint64_t busy_since_cycle_ = 0; ///< start of the open busy period (queue_ not empty)
};

} // namespace gap8
