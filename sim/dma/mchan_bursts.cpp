// MCHAN timing: the issuer walks the transfer FIFO in bursts; each burst slot books its
// L1 pieces against the TCDM banks and copies its bytes when it is done (mchan.h).
#include <algorithm>
#include <cstring>

#include "sim/dma/mchan.h"

namespace gap8 {

uint64_t Mchan::now_cycle() const { return domain_.cycle_at(engine_.now()); }

uint64_t Mchan::earliest_start(const Transfer& t) const {
    uint64_t at = std::max(t.start_cycle, issuer_free_cycle_);
    if (t.cmd.ext_to_l1 && !t.cursor.done()) at = std::max(at, ext_free_cycle_);
    return at;
}

Mchan::BurstSlot* Mchan::free_slot() {
    for (uint32_t i = 0; i < params_.max_outstanding_bursts; ++i)
        if (!slots_[i].busy) return &slots_[i];
    return nullptr;
}

// Schedules the issuer for the head of the FIFO, unless it is scheduled already, has
// nothing to do, or waits for a slot (the slot's end re-arms it).
void Mchan::arm_issuer() {
    if (issuing_.empty() || issue_event_.scheduled()) return;
    const Transfer& t = issuing_.front();
    if (!t.cursor.done() && !free_slot()) return;
    const uint64_t at = std::max(earliest_start(t), now_cycle());
    engine_.schedule_at_cycle(issue_event_, domain_, at);
}

void Mchan::on_issue() {
    const uint64_t now = now_cycle();
    while (!issuing_.empty()) {
        auto t = issuing_.begin();
        if (earliest_start(*t) > now) break;
        if (t->cursor.done()) { // size 0: nothing to move, it ends at its start
            release_entry(*t);
            complete(t, issuing_, now);
            continue;
        }
        BurstSlot* slot = free_slot();
        if (!slot) break;
        release_entry(*t);
        issue_burst(t, *slot, now);
        if (t->cursor.done()) in_flight_.splice(in_flight_.end(), issuing_, t);
    }
    serve_queue_waiters(now);
    arm_issuer();
}

uint64_t Mchan::book_piece(std::vector<uint64_t>& ports, uint64_t& floor, uint32_t offset, uint64_t ready) {
    auto port = std::min_element(ports.begin(), ports.end());
    const uint64_t want = std::max({ready, *port, floor});
    const uint64_t served = l1_.access(offset, want);
    stats_.l1_conflict_cycles += served - want;
    *port = served + 1;
    floor = served;
    return served;
}

namespace {

/// Bytes of the L1 piece that starts at `offset` with `left` bytes to go: up to the word end.
uint32_t piece_bytes(uint32_t offset, uint32_t left) { return std::min(4 - (offset & 3), left); }

} // namespace

void Mchan::issue_burst(TransferList::iterator t, BurstSlot& slot, uint64_t now) {
    const MchanBurst b = t->cursor.next(params_.max_burst_bytes);
    const uint32_t occupancy = ext_cycles(b.bytes);
    slot.transfer = t;
    slot.burst = b;
    slot.busy = true;
    ++t->bursts_in_flight;
    ++stats_.bursts;
    const uint32_t l2_latency = bridge_.params().l2_latency_soc_cycles;
    if (t->cmd.ext_to_l1) {
        // The read request takes the ext port and leaves for the bridge; the data come back across it.
        slot.issue_cycle = now;
        slot.booked = false;
        ext_free_cycle_ = now + occupancy;
        issuer_free_cycle_ = now + occupancy;
        slot.soc_start = bridge_.book(bridge_.arrival_soc_cycle(now), b.bytes);
        const uint32_t first = piece_bytes(b.l1_offset, b.bytes);
        const uint64_t back = bridge_.beat_back_cycle(
            slot.soc_start, (first - 1) / bridge_.params().bytes_per_soc_cycle, l2_latency);
        engine_.schedule_at_cycle(slot.event, domain_, std::max(back, now + ext_cycles(first)));
        return;
    }
    // L1 -> ext: read the burst out of L1 now, then send it on the ext port and across the bridge.
    uint64_t last_read = now;
    for (uint32_t done = 0; done < b.bytes;) {
        const uint32_t n = piece_bytes(b.l1_offset + done, b.bytes - done);
        last_read = book_piece(read_ports_free_cycle_, read_floor_cycle_, b.l1_offset + done, now);
        done += n;
    }
    issuer_free_cycle_ = last_read + 1;
    const uint64_t out = std::max(last_read + 1, ext_free_cycle_);
    ext_free_cycle_ = out + occupancy;
    slot.issue_cycle = out;
    slot.booked = true;
    // The bridge writes the burst in one run of beats that the last beat, leaving at out + occupancy - 1,
    // can follow.
    const uint32_t beats = bridge_.beats_of(b.bytes);
    const uint64_t first_at = bridge_.arrival_soc_cycle(out);
    const uint64_t last_at = bridge_.arrival_soc_cycle(out + occupancy - 1);
    const uint64_t start =
        bridge_.book(std::max(first_at, last_at - std::min<uint64_t>(last_at, beats - 1)), b.bytes);
    engine_.schedule_at_cycle(slot.event, domain_, bridge_.beat_back_cycle(start, beats - 1, l2_latency));
}

void Mchan::on_burst_event(BurstSlot& slot) {
    const uint64_t now = now_cycle();
    if (slot.booked) {
        finish_burst(slot, now);
        return;
    }
    // ext -> L1, first piece arrived: book every piece of the burst at its arrival. The DMA's port takes
    // W bytes a cycle, as the beats come back across the bridge.
    const MchanBurst& b = slot.burst;
    const uint32_t l2_latency = bridge_.params().l2_latency_soc_cycles;
    const uint32_t w = bridge_.params().bytes_per_soc_cycle;
    uint64_t arrival = slot.issue_cycle, last_write = now;
    for (uint32_t done = 0; done < b.bytes;) {
        const uint32_t n = piece_bytes(b.l1_offset + done, b.bytes - done);
        done += n;
        arrival = std::max(bridge_.beat_back_cycle(slot.soc_start, (done - 1) / w, l2_latency),
                           arrival + ext_cycles(n));
        last_write = book_piece(write_ports_free_cycle_, write_floor_cycle_, b.l1_offset + done - n, arrival);
    }
    slot.booked = true;
    engine_.schedule_at_cycle(slot.event, domain_, last_write + 1);
}

void Mchan::finish_burst(BurstSlot& slot, uint64_t cycle) {
    const MchanBurst& b = slot.burst;
    uint8_t* l1 = l1_.ram().data() + b.l1_offset;
    uint8_t* l2 = l2_.data() + b.ext_offset;
    const auto t = slot.transfer;
    if (t->cmd.ext_to_l1) {
        std::memcpy(l1, l2, b.bytes);
        l1_.ram().invalidate_code(b.l1_offset, b.bytes);
        stats_.bytes_ext_to_l1 += b.bytes;
    } else {
        std::memcpy(l2, l1, b.bytes);
        l2_.invalidate_code(b.ext_offset, b.bytes);
        stats_.bytes_l1_to_ext += b.bytes;
    }
    slot.busy = false;
    if (--t->bursts_in_flight == 0 && t->cursor.done()) complete(t, in_flight_, cycle);
    arm_issuer();
}

void Mchan::complete(TransferList::iterator t, TransferList& list, uint64_t cycle) {
    pending_bytes_[t->counter] -= t->cmd.size_bytes;
    if (transfer_observer_) transfer_observer_(true, t->channel, cycle, t->cmd.size_bytes, t->cmd.ext_to_l1);
    if (pending_bytes_[t->counter] == 0) {
        const MchanCommand& c = t->cmd;
        const uint32_t bits =
            (c.event_on_end ? 1u << kEventLineDma : 0u) | (c.irq_on_end ? 1u << kEventLineDmaIrq : 0u);
        uint32_t cores = t->channel < kClusterChannels ? 1u << t->channel : 0u;
        if (c.broadcast) cores = (1u << kClusterChannels) - 1;
        if (bits && cores && raise_event_) raise_event_(cores, bits, cycle);
    }
    if (--transfers_in_progress_ == 0 && cycle > busy_since_cycle_)
        stats_.busy_cycles += cycle - busy_since_cycle_;
    list.erase(t);
}

} // namespace gap8
