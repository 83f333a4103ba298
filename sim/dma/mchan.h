#pragma once
// The cluster DMA, MCHAN v6 (gap8.md A6, C2; GVSoC mchan_v6_impl.cpp): moves bytes
// between L2 and the cluster's TCDM in bursts, with bank contention against the cores.
//
// Programming model (per channel: cluster cores 0..7 through their demux window, the FC
// as channel 8 through the global window):
//   * QUEUE read: allocates the lowest free transfer counter (16, shared by all channels)
//     and returns its id; the channel's next commands count on it. With none free, the
//     core sleeps (req.wait) and is woken with the id when one is freed, in FIFO order.
//   * QUEUE writes: the command words (mchan_command.h). The command counts on the
//     counter the channel's last QUEUE read returned; several commands may share one.
//   * STATUS read: bits [15:0] = counters with bytes still to move, bits [31:16] =
//     allocated counters (they stay set until freed). STATUS write: frees the counters set.
//   * End of a transfer whose counter has no bytes left: ELE raises event line 8 (dma_0)
//     and ILE line 9 (dma_1; interrupts are the event unit's business) to the channel's
//     core, or to all 8 cluster cores with BLE. Without BLE the FC's channel raises
//     nothing (GVSoC raises its dma_ext line 22, not modelled). A size-0 command moves
//     nothing and ends at its start, raising its events.
//   * Not modelled: INC = 0, ext memories other than L2, and GVSoC's queue structure (below).
//
// Issuing a command, in cluster cycles; Q = queue_depth, C = command_latency.
//   * Each QUEUE read and each command word is a load or store of the core through its window
//     (the demux window, cluster.demux_dma; the global one, cluster.dma): it costs the core
//     what any access to that window costs, load_cycles or store_cycles plus the window's
//     latency_cycles (1 + 0 with the defaults: [CV32] store 1, [CFG] router latency 0, A5),
//     and the MCHAN adds nothing to it ([GVG] mchan_v6_impl.cpp answers a QUEUE write at once).
//     A 1D command is thus 3 stores, a 2D one 4, after the QUEUE read that took its counter.
//   * A word reaches the MCHAN at the cycle its store is done (the window's latency included);
//     a command is accepted at r, the cycle its last word reaches it, and may start at r + C
//     (C assumed 1: no per-command cost is documented, gap8.md E).
//   * The queue: Q entries for commands accepted and not yet taken by the issuer, all
//     channels together. An entry is taken at acceptance and freed when the issuer takes the
//     command (issues its first burst; a size-0 command at its end). A command word (any of
//     them, as GVSoC stalls every word of a channel whose queue is full) stored while all Q
//     entries are taken puts its core to sleep (req.wait); when an entry frees at cycle f,
//     the sleeping cores' words are taken in the order they came, each at max(f, its arrival),
//     and each core resumes at that cycle; one that completes a command takes the entry, so
//     the next waits for the next free one. A bad command is refused at its store, sleeping or
//     not. Only cluster cores can sleep: the FC gets a DeviceError on a full queue. The FC's
//     words count from the cycle its store issues (its window latency is in FC cycles).
//     Q = 16 follows the [SDK-doc] ("can queue up to 16 requests", A6): a silicon claim,
//     where GVSoC's queues (2 per core, [GVG] core_queue_depth, moved one a cycle into 8 per
//     direction, global_queue_depth, each direction with its own issuer) are a model of
//     another structure than this one FIFO with one issuer.
//
// Timing of the transfers, in cluster cycles; W = ext_bandwidth, P = l1_ports_per_direction,
// B = max_burst_bytes, O = max_outstanding_bursts. The L2 side is the cluster's SoC bridge
// (sim/mem/soc_bridge.h, shared with the cores and the icache): a burst's request crosses into the SoC
// clock domain, holds the bridge's SoC port for ceil(n / w) SoC cycles, and its beats come back across
// the crossing; back(e) below is the cluster cycle at which the beat holding byte e of the burst is back
// (a read), done_w the cycle the write response of a burst is back (soc_bridge.h gives both).
//   One FIFO of transfers, handled in order by one issuer. A transfer accepted at cycle r
//   starts at s = max(r + C, the issuer being free, for ext->L1 the ext port being free).
//   It is cut into bursts of at most B bytes that never cross a 2D line (a 2D line shorter
//   than B is a burst of its own, even where the ext lines touch; 1D bursts are B bytes,
//   the last what is left); a burst holds one of O slots from its issue until it is done.
//   L1 is accessed in pieces that never cross a 4-byte word, each booked through
//   Tcdm::access (bank conflicts with cores, and with the DMA's other direction, delay
//   it); a port serves one piece per cycle; pieces of a direction are served in order.
//   * ext->L1 burst of n bytes issued at i (i >= s, the ext port free, a slot free): the
//     ext port is busy for ceil(n/W) cycles, which also frees the issuer; its request leaves
//     for the bridge at i. The DMA's port takes the data W bytes a cycle as they come back:
//     the piece of m bytes that ends at byte e arrives at a(e) = max(back(e), a(previous) +
//     ceil(m/W)), a(previous) = i for the first, and is written at the first cycle >= that
//     with a free write port and a free bank. The burst is done the cycle after its last
//     piece is written.
//   * L1->ext burst started at t (t >= s, a slot free): its pieces are read from t on; the
//     issuer is free the cycle after the last read R; the burst goes out on the ext port at
//     x = max(R + 1, ext port free), busy ceil(n/W) cycles; its first beat leaves for the bridge
//     at x, its last at x + ceil(n/W) - 1, and the bridge writes it in one run of beats that
//     starts no earlier than the last beat can follow. The burst is done when the write's
//     response is back, done_w.
//   * A transfer completes when its last burst is done; the bytes of a burst are copied at
//     its done cycle (programs wait for the end before they touch the data).
//   With an idle DMA, TCDM and bridge, a cluster as fast as the SoC side or slower (the DMA's port,
//   W = 4 B per cluster cycle, is then the narrower one) and equal clocks, a 1D ext->L1 transfer of
//   N >= 1 bytes completes at r + C + D + ceil(N/W) + 1, D = the bridge's one-beat round trip less one
//   cycle (13 with the defaults: 2 + 2 + 8 + 2 - 1); e.g. N = 4 -> r + 16, 256 -> r + 79. An L1->ext
//   one at r + C + ceil(p/P) + ceil(N/W) + D (p = L1 pieces of the first burst). With the SoC
//   clock at half the cluster's, the SoC side moves w / 2 = 4 B per cluster cycle and the SoC part of
//   D doubles; below that, the SoC side is the narrower one (tests/unit/test_cluster_timing.cpp).
//   Cores issuing commands faster than the DMA moves them stall once Q wait: e.g. DORY's
//   per-pixel output copies (dory_dma.c, a 1D L1->ext command of `channels` bytes per pixel,
//   3 stores each, from 8 cores) go out no faster than the ext port (ceil(n/W) cycles each)
//   and the O slots (each held from the burst's L1 reads to its end, about ceil(n/W) + D + 2
//   cycles) allow, so the cores' command words wait for queue entries.
//
// Events: one issuer event, and one event per burst slot (ext->L1: one when its first
// piece arrives, which books the burst's L1 pieces, then one when it is done; L1->ext: the
// reads are booked when the burst starts, then one event when it is done). Nothing is
// scheduled when the DMA is idle. Bookings are at most about one burst ahead of the event
// that makes them, well inside the Tcdm calendar.
#include <cstdint>
#include <deque>
#include <functional>
#include <list>
#include <memory>
#include <vector>

#include "sim/dma/mchan_command.h"
#include "sim/dma/mchan_params.h"
#include "sim/engine/clock_domain.h"
#include "sim/engine/engine.h"
#include "sim/engine/event.h"
#include "sim/mem/core_waker.h"
#include "sim/mem/device.h"
#include "sim/mem/ram.h"
#include "sim/mem/soc_bridge.h"
#include "sim/mem/tcdm.h"

namespace gap8 {

struct MchanStats {
    uint64_t bytes_ext_to_l1 = 0;
    uint64_t bytes_l1_to_ext = 0;
    uint64_t transfers_1d = 0;
    uint64_t transfers_2d = 0;
    uint64_t busy_cycles = 0; ///< cycles with at least one transfer accepted and not complete
    uint64_t bursts = 0;
    uint64_t l1_conflict_cycles = 0; ///< cycles DMA pieces waited for a TCDM bank another requester had
    uint64_t counter_waits = 0;      ///< QUEUE reads that slept for a free counter
    uint64_t queue_waits = 0;        ///< QUEUE writes (command words) that slept for a queue entry
    uint64_t queue_wait_cycles = 0;  ///< their cores' cycles asleep, counted when each resumes
};

class Mchan {
  public:
    /// Raises `event_bits` to the cluster cores in `core_mask` at `cycle` (the event unit).
    using RaiseEvent = std::function<void(uint32_t core_mask, uint32_t event_bits, uint64_t cycle)>;

    static constexpr uint32_t kClusterChannels = 8; ///< one per cluster core
    static constexpr uint32_t kFcChannel = 8;       ///< the global window's channel
    static constexpr uint32_t kQueueOffset = 0x0;
    static constexpr uint32_t kStatusOffset = 0x4;
    static constexpr uint32_t kEventLineDma = 8;    ///< dma_0: ELE
    static constexpr uint32_t kEventLineDmaIrq = 9; ///< dma_1: ILE
    static constexpr uint32_t kMaxCounters = 16;    ///< STATUS has 16 busy and 16 allocated bits

    Mchan(Engine& engine, const ClockDomain& cluster_domain, const DmaParams& params, Tcdm& l1,
          uint32_t l1_base, uint32_t l1_alias_base, Ram& l2, uint32_t l2_base, SocBridge& bridge,
          CoreWaker& waker, RaiseEvent raise_event);
    Mchan(const Mchan&) = delete;
    Mchan& operator=(const Mchan&) = delete;

    /// Each cluster core's private command window; the channel is the requesting core.
    Device& demux() { return demux_; }
    /// The global window: the FC's channel, whoever uses it.
    Device& global() { return global_; }

    const MchanStats& stats() const { return stats_; }
    /// A transfer was accepted (`end` false; `cycle`: accepted + the command latency, when it may start)
    /// or completed (`end` true): its channel, bytes and direction. Once per transfer and edge, off the hot
    /// path (the timeline).
    using TransferObserver =
        std::function<void(bool end, uint32_t channel, uint64_t cycle, uint32_t bytes, bool to_l1)>;
    void set_transfer_observer(TransferObserver observer) { transfer_observer_ = std::move(observer); }
    /// True if no transfer is queued or in flight.
    bool idle() const { return issuing_.empty() && in_flight_.empty(); }

  private:
    struct Transfer {
        MchanCommand cmd;
        uint32_t channel = 0;
        uint32_t counter = 0;
        uint64_t start_cycle = 0; ///< accept cycle + command latency
        bool started = false;     ///< the issuer took it: its queue entry is free
        MchanBurstCursor cursor;
        uint32_t bursts_in_flight = 0;
    };
    using TransferList = std::list<Transfer>;

    struct BurstSlot {
        Mchan* owner = nullptr;
        Event event = Event::bind<BurstSlot, &BurstSlot::fire>(this);
        TransferList::iterator transfer;
        MchanBurst burst;
        uint64_t issue_cycle = 0;
        uint64_t soc_start = 0; ///< ext->L1: the SoC cycle of its first beat at L2
        bool busy = false;
        bool booked = false; ///< its L1 pieces are booked; the next event is its end
        void fire() { owner->on_burst_event(*this); }
    };

    class Port : public Device {
      public:
        Port(Mchan& owner, bool global) : owner_(owner), global_(global) {}
        std::string_view name() const override { return global_ ? "mchan" : "mchan_demux"; }
        bool access(MemRequest& request) override;

      private:
        Mchan& owner_;
        bool global_;
    };

    struct Channel {
        uint32_t words[4] = {};
        uint32_t words_received = 0;
        int32_t counter = -1; ///< the last counter its QUEUE read returned
    };
    struct CounterWaiter {
        uint32_t channel;
        uint32_t core;
    };
    struct QueueWaiter { ///< a core whose command-word store found the queue full
        uint32_t channel;
        uint32_t core;
        uint32_t word;
        uint64_t cycle; ///< when the word reached the MCHAN
    };

    // Registers (mchan.cpp).
    bool access(MemRequest& req, uint32_t channel);
    void read_queue(MemRequest& req, uint32_t channel);
    void write_queue(MemRequest& req, uint32_t channel);
    void free_counters(MemRequest& req, uint32_t mask);
    uint32_t status() const;
    int32_t allocate_counter();
    /// Adds `word` to the channel's command; true if it completed one (then accepted at `cycle`).
    bool take_word(uint32_t channel, uint32_t word, uint64_t cycle);
    /// Checks a command and builds its transfer, accepted at `cycle`; throws DeviceError if it is bad.
    Transfer make_transfer(const MchanCommand& cmd, uint32_t channel, uint64_t cycle) const;
    void accept(const MchanCommand& cmd, uint32_t channel, uint64_t cycle);
    /// The issuer takes `t` (its first burst, or its end if it has no bytes): its queue entry frees.
    void release_entry(Transfer& t);
    /// Lets the cores that wait for a queue entry go on, in order, while entries are free.
    void serve_queue_waiters(uint64_t cycle);
    uint32_t l1_offset_of(const MchanCommand& cmd, uint32_t channel) const;
    uint32_t ext_offset_of(const MchanCommand& cmd, uint32_t channel) const;

    // Bursts and timing (mchan_bursts.cpp).
    uint64_t now_cycle() const;
    uint64_t earliest_start(const Transfer& t) const;
    BurstSlot* free_slot();
    void arm_issuer();
    void on_issue();
    void issue_burst(TransferList::iterator t, BurstSlot& slot, uint64_t now);
    void on_burst_event(BurstSlot& slot);
    void finish_burst(BurstSlot& slot, uint64_t cycle);
    void complete(TransferList::iterator t, TransferList& list, uint64_t cycle);
    /// Books a piece of `bytes` at L1 `offset`, ready at `ready`, on the first free of `ports`,
    /// not before `floor`; returns the cycle it is served in.
    uint64_t book_piece(std::vector<uint64_t>& ports, uint64_t& floor, uint32_t offset, uint64_t ready);
    uint32_t ext_cycles(uint32_t bytes) const {
        return (bytes + params_.ext_bandwidth_bytes_per_cycle - 1) / params_.ext_bandwidth_bytes_per_cycle;
    }

    Engine& engine_;
    const ClockDomain& domain_;
    const DmaParams params_;
    Tcdm& l1_;
    const uint32_t l1_base_;
    const uint32_t l1_alias_base_;
    Ram& l2_;
    const uint32_t l2_base_;
    SocBridge& bridge_;
    CoreWaker& waker_;
    RaiseEvent raise_event_;
    TransferObserver transfer_observer_;
    Port demux_{*this, false};
    Port global_{*this, true};

    Channel channels_[kClusterChannels + 1];
    uint32_t allocated_mask_ = 0;
    std::vector<uint64_t> pending_bytes_; ///< per counter: bytes of accepted, not complete transfers
    std::deque<CounterWaiter> counter_waiters_;
    uint32_t queued_ = 0; ///< commands accepted and not yet taken by the issuer
    std::deque<QueueWaiter> queue_waiters_;

    TransferList issuing_;   ///< FIFO of transfers with bursts still to issue
    TransferList in_flight_; ///< transfers fully issued, waiting for their bursts
    Event issue_event_ = Event::bind<Mchan, &Mchan::on_issue>(this);
    std::unique_ptr<BurstSlot[]> slots_;
    uint64_t issuer_free_cycle_ = 0;
    uint64_t ext_free_cycle_ = 0;
    std::vector<uint64_t> write_ports_free_cycle_; ///< first cycle each L1 write port is free
    std::vector<uint64_t> read_ports_free_cycle_;
    uint64_t write_floor_cycle_ = 0; ///< cycle of the last L1 write piece: pieces stay in order
    uint64_t read_floor_cycle_ = 0;

    MchanStats stats_;
    uint32_t transfers_in_progress_ = 0;
    uint64_t busy_since_cycle_ = 0;
};

} // namespace gap8
