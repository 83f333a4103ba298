// The block loop of Ri5cyCore: the per-instruction loop's rules (ri5cy_core.cpp run_loop), applied to a
// pre-decoded block (block_cache.h) where they can apply and nowhere else. Inside a block every entry but
// the first was entered from the one before it, so its icache line change and its load-use stall are
// known when the block is built; control transfers, hardware-loop ends, CSR and system instructions end a
// block, so that the state they change is checked once, at the next block's entry. What stays per
// instruction: the cycle limit (a device or the scheduler may end the run after any instruction), the
// cluster's sync limit before a memory access, and the instruction-mix counter.
#include <bit>

#include "sim/core/decode_cache.h"
#include "sim/core/ri5cy_core.h"
#include "sim/isa/decoder.h"

namespace gap8 {

namespace {

/// The instructions after which the next one's state is not known statically.
bool ends_block(const Decoded& d) {
    if (d.flags & Decoded::kControl) return true;
    switch (d.timing) {
    case TimingClass::Csr:    // may write mtvec, the hardware-loop registers, the counters
    case TimingClass::FenceI: // the fetch restarts
    case TimingClass::System: // ecall, ebreak, mret, wfi
    case TimingClass::HwLoop: // arms or moves a hardware loop
    case TimingClass::Elw:    // sleeps on the event unit
        return true;
    default: return false;
    }
}

/// Long enough that the block's entry costs little per instruction, short enough that a block cut by a
/// limit wastes little of its build.
constexpr uint32_t kMaxBlockEntries = 64;

} // namespace

void Ri5cyCore::build_block(Block& b) {
    // The first entry is fetched as the per-instruction loop fetches: it may trap (an instruction that
    // runs past the region's end), and then the block stays as it was, not current, and is not run.
    Decoded* slot = &fetch(b.pc);
    b.entries.clear();
    b.generation = *fetch_generation_;
    b.cut_watch = {HwLoops::kIdle, HwLoops::kIdle};
    b.cut_entries = 0;
    const uint32_t shift = icache_.line_shift();
    uint32_t pc = b.pc;
    for (;;) {
        BlockEntry e{.d = *slot, .slot = slot, .pc = pc};
        e.line = (pc + slot->length - 1) >> shift;
        e.rd_mask = (1u << slot->rd) & ~1u;
        e.load_mask = (slot->flags & Decoded::kLoad) ? e.rd_mask : 0;
        if (slot->flags & Decoded::kMem) e.checks |= BlockEntry::kMem;
        if (slot->flags & Decoded::kDynamic) e.checks |= BlockEntry::kDynamic;
        if (b.entries.empty()) {
            e.checks |= BlockEntry::kFirst;
        } else {
            const BlockEntry& before = b.entries.back();
            const uint32_t first_line = pc >> shift;
            if (first_line != before.line && e.line != first_line)
                e.checks |= BlockEntry::kLines;
            else if (e.line != before.line)
                e.checks |= BlockEntry::kLine;
            if (slot->reads & before.load_mask) e.checks |= BlockEntry::kStall;
        }
        b.entries.push_back(e);
        b.count = static_cast<uint32_t>(b.entries.size());
        if (ends_block(*slot) || b.count == kMaxBlockEntries) break;
        // The next instruction, if it is in this region and whole: else the block ends here and the next
        // block's first fetch decides (a trap at the right instruction, or another region).
        pc += slot->length;
        const uint32_t off = pc - fetch_base_;
        if (off >= fetch_size_) break;
        slot = &fetch_cache_[off >> 1];
        if (!slot->exec) {
            const uint8_t* p = fetch_ram_->data() + off;
            if (insn_length(uint32_t(p[0]) | uint32_t(p[1]) << 8) == 4 && off + 4 > fetch_size_) break;
            decode_into(*slot, pc);
        }
    }
}

Block& Ri5cyCore::block_at(uint32_t pc, Block* from) {
    if (from) {
        // A stale successor (run_blocks takes a current one): rebuilt in place. It is in the same fetch
        // region as `from` (chain() below), so the region is current.
        for (int i = 0; i < 2; ++i)
            if (from->next_pc[i] == pc) {
                build_block(*from->next[i]);
                return *from->next[i];
            }
    }
    bool same_region = true;
    if (pc - fetch_base_ >= fetch_size_) {
        switch_fetch_region(pc);
        same_region = false;
    }
    Block* b = blocks_.find(pc);
    if (!b) {
        fetch(pc); // a fetch that traps adds no block
        b = &blocks_.add(pc);
        build_block(*b);
    } else if (b->generation != *fetch_generation_) {
        build_block(*b);
    }
    if (from && same_region) from->chain(pc, b);
    return *b;
}

void Ri5cyCore::run_blocks() {
    Hart& h = hart_;
    if (h.cycles >= h.clock.cycle_limit()) return;
    const uint32_t line_shift = icache_.line_shift();
    Block* from = nullptr;
    for (;;) {
        // The successors a block remembers are in its fetch region, so the region is current.
        Block* next_block = nullptr;
        if (from) [[likely]] {
            if (from->next_pc[0] == h.pc)
                next_block = from->next[0];
            else if (from->next_pc[1] == h.pc)
                next_block = from->next[1];
        }
        Block& b =
            next_block && next_block->generation == *fetch_generation_ ? *next_block : block_at(h.pc, from);
        from = &b;
        const uint32_t n = h.hwloop.armed ? b.entries_to_run(h.hwloop.watch) : b.count;
        const BlockEntry* const first = b.entries.data();
        const BlockEntry* const last = first + n - 1;
        for (const BlockEntry* e = first;; ++e) {
            const Decoded& d = e->d;
            const uint32_t pc = e->pc;
            if (e->checks) [[unlikely]] {
                const uint8_t checks = e->checks;
                if (checks & BlockEntry::kMem) {
                    const bool strict = e->slot->flags & Decoded::kStrict;
                    if (h.cycles >= (strict ? h.strict_sync_limit : h.mem_sync_limit)) {
                        if (e != first) set_hazards(e[-1]);
                        h.pc = pc;
                        sync_stop_ = true;
                        return;
                    }
                }
                if (checks & BlockEntry::kFirst) {
                    fetch_new_lines(pc, d.length, line_shift);
                    if (d.reads & load_rd_mask_) load_use_stall();
                } else {
                    // Inside the block: the line before is e[-1].line, and no redirect is pending.
                    if (checks & BlockEntry::kLine) {
                        if (!fetch_cached_ || icache_.hit_ready(e->line, h.cycles))
                            fetch_line_ = e->line;
                        else
                            fetch_lines(pc, d.length);
                    } else if (checks & BlockEntry::kLines) {
                        fetch_lines(pc, d.length);
                    }
                    if (checks & BlockEntry::kStall) load_use_stall();
                }
                if (checks & BlockEntry::kDynamic) {
                    if (e != first) prev_rd_mask_ = e[-1].rd_mask;
                    h.cycles += dynamic_cycles(d);
                }
            }
            // Counted before executing, so that a CSR read of mcycle or a device sees this instruction's
            // time.
            h.cycles += d.cycles;
            ++h.stats.mix[d.counter_index];
            h.pc = pc;
            uint32_t next = d.exec(h, d, pc);
            h.x[0] = 0;
            bool leave = e == last;
            if (leave) {
                if (d.flags & Decoded::kControl)
                    if (next != pc + d.length || (d.timing == TimingClass::Branch && h.branch_taken))
                        redirect(d, next);
                // The end of an active hardware loop: back to its start in zero cycles (no redirect). Only
                // the last entry can be one (entries_to_run), as the loops were when the block began or as
                // this entry left them (lp.*, a CSR write).
                if (h.hwloop.armed) [[unlikely]]
                    if (pc == h.hwloop.watch[0] || pc == h.hwloop.watch[1]) next = h.hwloop.at_end(pc, next);
            } else if ((e->checks & BlockEntry::kMem) && *fetch_generation_ != b.generation) [[unlikely]] {
                leave = true; // it wrote code: the next instruction is fetched anew
            }
            if (h.cycles >= h.clock.cycle_limit()) [[unlikely]] {
                set_hazards(*e);
                h.pc = next;
                // A device ended the loop (the bus said yield or wait): this instruction reaches a
                // device, so from now on it waits for strict time order (cluster cores).
                if (h.clock.stop & (CoreClock::kWait | CoreClock::kYield)) e->slot->flags |= Decoded::kStrict;
                return;
            }
            if (leave) {
                set_hazards(*e);
                h.pc = next;
                break;
            }
        }
    }
}

} // namespace gap8
