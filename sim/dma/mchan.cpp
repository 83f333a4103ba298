// The MCHAN register interface: counters, STATUS, and the assembly and checking of
// commands. The bursts are in mchan_bursts.cpp.
#include "sim/dma/mchan.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace gap8 {

namespace {

void check_param(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(fmt::format("cluster.dma: {}", what));
}

} // namespace

Mchan::Mchan(Engine& engine, const ClockDomain& cluster_domain, const DmaParams& params, Tcdm& l1,
             uint32_t l1_base, uint32_t l1_alias_base, Ram& l2, uint32_t l2_base, SocBridge& bridge,
             CoreWaker& waker, RaiseEvent raise_event)
    : engine_(engine), domain_(cluster_domain), params_(params), l1_(l1), l1_base_(l1_base),
      l1_alias_base_(l1_alias_base), l2_(l2), l2_base_(l2_base), bridge_(bridge), waker_(waker),
      raise_event_(std::move(raise_event)), pending_bytes_(params.counters, 0),
      slots_(std::make_unique<BurstSlot[]>(params.max_outstanding_bursts)),
      write_ports_free_cycle_(params.l1_ports_per_direction, 0),
      read_ports_free_cycle_(params.l1_ports_per_direction, 0) {
    check_param(params.counters >= 1 && params.counters <= kMaxCounters,
                "counters must be 1..16 (MCHAN v6 STATUS has 16 busy and 16 allocated bits)");
    check_param(params.max_burst_bytes >= 1, "max_burst_bytes must be >= 1");
    check_param(params.max_outstanding_bursts >= 1, "max_outstanding_bursts must be >= 1");
    check_param(params.ext_bandwidth_bytes_per_cycle >= 1, "ext_bandwidth_bytes_per_cycle must be >= 1");
    check_param(params.l1_ports_per_direction >= 1, "l1_ports_per_direction must be >= 1");
    check_param(params.queue_depth >= 1, "queue_depth must be >= 1");
    for (uint32_t i = 0; i < params.max_outstanding_bursts; ++i)
        slots_[i].owner = this;
}

bool Mchan::Port::access(MemRequest& req) {
    uint32_t channel = kFcChannel;
    if (!global_) {
        // Only cluster cores (cluster 0, cores 0..7) have a demux window.
        const uint32_t cluster = req.initiator >> 5, core = req.initiator & 0x1f;
        if (cluster != 0 || core >= kClusterChannels) return false;
        channel = core;
    }
    return owner_.access(req, channel);
}

bool Mchan::access(MemRequest& req, uint32_t channel) {
    if (req.size != 4) return false;
    switch (req.offset) {
    case kQueueOffset:
        if (req.is_write)
            write_queue(req, channel);
        else
            read_queue(req, channel);
        return true;
    case kStatusOffset:
        if (req.is_write)
            free_counters(req, req.data);
        else
            req.data = status();
        return true;
    default: return false;
    }
}

uint32_t Mchan::status() const {
    uint32_t busy = 0;
    for (uint32_t i = 0; i < params_.counters; ++i)
        busy |= (pending_bytes_[i] != 0 ? 1u : 0u) << i;
    return busy | (allocated_mask_ << 16);
}

int32_t Mchan::allocate_counter() {
    const uint32_t all = (1u << params_.counters) - 1;
    const uint32_t free = ~allocated_mask_ & all;
    if (free == 0) return -1;
    const int32_t id = std::countr_zero(free);
    allocated_mask_ |= 1u << id;
    return id;
}

void Mchan::read_queue(MemRequest& req, uint32_t channel) {
    const int32_t id = allocate_counter();
    if (id >= 0) {
        channels_[channel].counter = id;
        req.data = static_cast<uint32_t>(id);
        return;
    }
    // No counter free: the core sleeps until one is freed. Only cluster cores can be woken
    // through the cluster's waker.
    const uint32_t cluster = req.initiator >> 5, core = req.initiator & 0x1f;
    if (cluster != 0 || core >= kClusterChannels)
        throw DeviceError(
            "dma",
            fmt::format("mchan channel {}: initiator 0x{:x} read QUEUE with all {} counters allocated; "
                        "only cluster cores can wait for a counter",
                        channel, req.initiator, params_.counters));
    req.wait = true;
    counter_waiters_.push_back({channel, core});
    ++stats_.counter_waits;
}

void Mchan::free_counters(MemRequest& req, uint32_t mask) {
    allocated_mask_ &= ~(mask & ((1u << params_.counters) - 1));
    const uint64_t cycle = domain_.cycle_at(req.time_ps);
    while (!counter_waiters_.empty()) {
        const int32_t id = allocate_counter();
        if (id < 0) break;
        const CounterWaiter w = counter_waiters_.front();
        counter_waiters_.pop_front();
        channels_[w.channel].counter = id;
        waker_.wake(w.core, cycle, static_cast<uint32_t>(id));
        req.yield = true;
    }
}

void Mchan::write_queue(MemRequest& req, uint32_t channel) {
    // A word reaches the MCHAN when its store is done: the core's cycle after the store plus the
    // window's latency, which for a cluster core is in cluster cycles. The FC's latency is in FC
    // cycles, which this model does not know: its words count from the store's cycle.
    const uint32_t cluster = req.initiator >> 5, core = req.initiator & 0x1f;
    const bool cluster_core = cluster == 0 && core < kClusterChannels;
    const uint64_t cycle = domain_.cycle_at(req.time_ps) + (cluster_core ? req.latency_cycles : 0);
    if (queued_ < params_.queue_depth) {
        if (take_word(channel, req.data, cycle))
            req.yield = true; // the scheduler must see the engine event the command scheduled
        return;
    }
    // The queue is full: the core sleeps until the issuer takes a command (GVSoC stalls every
    // word of the channel likewise, [GVG] mchan_v6_impl.cpp handle_queue_write).
    if (!cluster_core)
        throw DeviceError(
            "dma", fmt::format("mchan channel {}: initiator 0x{:x} wrote QUEUE with all {} queue entries "
                               "taken; only cluster cores can wait for a queue entry",
                               channel, req.initiator, params_.queue_depth));
    const Channel& ch = channels_[channel];
    const uint32_t first = ch.words_received == 0 ? req.data : ch.words[0];
    if (ch.words_received + 1 == MchanCommand::words_needed(first)) {
        // The word completes a command: check it now, so that a bad one faults the core that wrote it.
        uint32_t words[4] = {ch.words[0], ch.words[1], ch.words[2], ch.words[3]};
        words[ch.words_received] = req.data;
        (void)make_transfer(MchanCommand::decode(words), channel, cycle);
    }
    req.wait = true;
    queue_waiters_.push_back({channel, core, req.data, cycle});
    ++stats_.queue_waits;
}

bool Mchan::take_word(uint32_t channel, uint32_t word, uint64_t cycle) {
    Channel& ch = channels_[channel];
    ch.words[ch.words_received++] = word;
    if (ch.words_received < MchanCommand::words_needed(ch.words[0])) return false;
    ch.words_received = 0;
    accept(MchanCommand::decode(ch.words), channel, cycle);
    return true;
}

void Mchan::release_entry(Transfer& t) {
    if (t.started) return;
    t.started = true;
    --queued_;
}

void Mchan::serve_queue_waiters(uint64_t cycle) {
    while (!queue_waiters_.empty() && queued_ < params_.queue_depth) {
        const QueueWaiter w = queue_waiters_.front();
        queue_waiters_.pop_front();
        const uint64_t at = std::max(cycle, w.cycle);
        stats_.queue_wait_cycles += at - w.cycle;
        take_word(w.channel, w.word, at);
        waker_.wake(w.core, at, 0); // a store: the value is not used
    }
}

uint32_t Mchan::l1_offset_of(const MchanCommand& c, uint32_t channel) const {
    const uint64_t l1_size = l1_.ram().size_bytes();
    for (uint32_t base : {l1_base_, l1_alias_base_}) {
        const uint64_t off = uint64_t{c.l1_addr} - base;
        if (c.l1_addr >= base && off + c.size_bytes <= l1_size) return static_cast<uint32_t>(off);
    }
    throw DeviceError("dma",
                      fmt::format("mchan channel {}: L1 range 0x{:08x} + {} bytes is outside the TCDM "
                                  "(0x{:08x} or alias 0x{:08x}, {} bytes)",
                                  channel, c.l1_addr, c.size_bytes, l1_base_, l1_alias_base_, l1_size));
}

uint32_t Mchan::ext_offset_of(const MchanCommand& c, uint32_t channel) const {
    const uint64_t extent = c.ext_extent_bytes();
    const uint64_t off = uint64_t{c.ext_addr} - l2_base_;
    if (c.ext_addr >= l2_base_ && off + extent <= l2_.size_bytes()) return static_cast<uint32_t>(off);
    const std::string shape = c.two_d ? fmt::format(" (2D: {} lines of {} bytes, stride {})", c.lines(),
                                                    c.line_bytes, c.stride_bytes)
                                      : "";
    throw DeviceError(
        "dma", fmt::format("mchan channel {}: ext range 0x{:08x} + {} bytes{} is outside L2 (0x{:08x}, {} "
                           "bytes); only L2 is modelled as external memory",
                           channel, c.ext_addr, extent, shape, l2_base_, l2_.size_bytes()));
}

Mchan::Transfer Mchan::make_transfer(const MchanCommand& cmd, uint32_t channel, uint64_t cycle) const {
    const Channel& ch = channels_[channel];
    if (ch.counter < 0)
        throw DeviceError(
            "dma", fmt::format("mchan channel {}: command 0x{:08x} written before any QUEUE read allocated a "
                               "counter",
                               channel, ch.words[0]));
    if (cmd.two_d && cmd.line_bytes == 0 && cmd.size_bytes != 0)
        throw DeviceError("dma",
                          fmt::format("mchan channel {}: 2D command of {} bytes with a line length of 0",
                                      channel, cmd.size_bytes));
    return Transfer{.cmd = cmd,
                    .channel = channel,
                    .counter = static_cast<uint32_t>(ch.counter),
                    .start_cycle = cycle + params_.command_latency_cycles,
                    .cursor = MchanBurstCursor(cmd, l1_offset_of(cmd, channel), ext_offset_of(cmd, channel))};
}

void Mchan::accept(const MchanCommand& cmd, uint32_t channel, uint64_t cycle) {
    const Transfer t = make_transfer(cmd, channel, cycle);
    ++(cmd.two_d ? stats_.transfers_2d : stats_.transfers_1d);
    pending_bytes_[t.counter] += cmd.size_bytes;
    if (transfers_in_progress_++ == 0) busy_since_cycle_ = cycle;
    ++queued_;
    if (transfer_observer_) transfer_observer_(false, channel, t.start_cycle, cmd.size_bytes, cmd.ext_to_l1);
    issuing_.push_back(t);
    arm_issuer();
}

} // namespace gap8
