#include "sim/core/ri5cy_core.h"

#include <bit>

#include "sim/core/decode_cache.h"
#include "sim/core/mem_fault_trap.h"
#include "sim/core/timing.h"
#include "sim/isa/decoder.h"

namespace gap8 {

Ri5cyCore::Ri5cyCore(std::string name, Bus& bus, const CoreTimingParams& timing, Icache& icache,
                     uint32_t hart_id)
    : name_(std::move(name)), bus_(bus), timing_(timing), icache_(icache) {
    hart_.bus = &bus;
    hart_.csr.mhartid = hart_id;
}

void Ri5cyCore::reset(uint32_t pc) {
    if (settled_) { // restarted while asleep: from where it fell asleep
        hart_.cycles = settled_from_cycles_;
        hart_.stats.sleep_cycles = settled_from_sleep_;
        settled_ = false;
    }
    for (uint32_t& r : hart_.x)
        r = 0;
    hart_.pc = pc;
    hart_.hwloop = {};
    fault_.reset();
    fetch_size_ = 0;
    fetch_line_ = ~0u;
    redirected_ = false;
    load_rd_mask_ = prev_rd_mask_ = 0;
    if (regions_) regions_->enter(pc, hart_.cycles);
}

void Ri5cyCore::start(uint32_t pc, uint64_t cycle) {
    const bool first = hart_.stats.instructions() == 0;
    reset(pc);
    if (hart_.cycles < cycle) hart_.cycles = cycle;
    // Before its first start a core has no cycles (CoreProbe::cycles): nor have its regions.
    if (regions_ && first) regions_->restart(pc, hart_.cycles);
}

void Ri5cyCore::set_code_regions(const CodeRegions* table) {
    regions_ = table ? std::make_unique<RegionClock>(*table, hart_.pc, hart_.cycles) : nullptr;
}

// Out of line: inlined, this cold path changes the run loop's register allocation (callgrind: +1 % host
// instructions on int_bench).
[[gnu::noinline]] void Ri5cyCore::switch_fetch_region(uint32_t pc) {
    Region* r = bus_.find(pc, 2);
    if (!r || !r->ram) throw Trap{TrapCause::InstructionAccessFault, pc};
    fetch_base_ = r->base;
    fetch_size_ = r->size;
    fetch_ram_ = r->ram;
    DecodeCache& cache = DecodeCache::of(*r->ram);
    fetch_cache_ = cache.slots();
    fetch_generation_ = cache.generation();
    fetch_cached_ = r->cached_fetch;
    fetch_line_ = ~0u;
}

void Ri5cyCore::decode_into(Decoded& slot, uint32_t pc) {
    uint32_t off = pc - fetch_base_;
    const uint8_t* p = fetch_ram_->data() + off;
    uint32_t bits = uint32_t(p[0]) | uint32_t(p[1]) << 8;
    if (insn_length(bits) == 4) {
        if (off + 4 > fetch_size_) throw Trap{TrapCause::InstructionAccessFault, pc + 2};
        bits |= uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
        fetch_ram_->mark_code(off + 2);
    }
    fetch_ram_->mark_code(off);
    Decoded d = decode(bits);
    bind_timing(d, timing_);
    slot = d;
}

Decoded& Ri5cyCore::fetch(uint32_t pc) {
    uint32_t off = pc - fetch_base_;
    if (off >= fetch_size_) [[unlikely]] {
        switch_fetch_region(pc);
        off = pc - fetch_base_;
    }
    Decoded& slot = fetch_cache_[off >> 1];
    if (!slot.exec) [[unlikely]]
        decode_into(slot, pc);
    return slot;
}

void Ri5cyCore::fetch_lines(uint32_t pc, uint32_t length) {
    if (redirected_) {
        redirected_ = false;
        if ((pc & 2) && length == 4) charge_unaligned_target();
    }
    uint32_t shift = icache_.line_shift();
    uint32_t first = pc >> shift, last = (pc + length - 1) >> shift;
    for (uint32_t line = first; line <= last; ++line) {
        if (line == fetch_line_) continue;
        if (fetch_cached_) {
            const auto [stall, miss] = icache_.access(line << shift, hart_.cycles);
            if (stall) {
                if (miss) ++hart_.stats.icache_misses;
                hart_.stats.icache_stall_cycles += stall;
                hart_.cycles += stall;
            }
        }
        fetch_line_ = line;
    }
}

uint32_t Ri5cyCore::dynamic_cycles(const Decoded& d) {
    CoreStats& s = hart_.stats;
    switch (d.timing) {
    case TimingClass::Div: {
        // RI5CY's serial divider: 3 + the divisor's leading zeros, 35 for a zero divisor (gap8.md B1).
        uint32_t divisor = hart_.x[d.rs2];
        uint32_t cycles = divisor == 0
                              ? timing_.div_by_zero_cycles
                              : timing_.div_base_cycles + static_cast<uint32_t>(std::countl_zero(divisor));
        s.muldiv_stall_cycles += cycles - 1;
        return cycles;
    }
    case TimingClass::Mulh: s.muldiv_stall_cycles += d.cycles - 1; return 0;
    case TimingClass::Jal: s.jump_stall_cycles += d.cycles - 1; return 0;
    case TimingClass::Elw: s.elw_extra_cycles += d.cycles > 1 ? d.cycles - 1 : 0; return 0;
    case TimingClass::Jalr:
        s.jump_stall_cycles += d.cycles - 1;
        if (d.reads & prev_rd_mask_) {
            s.jalr_dependency_stall_cycles += timing_.jalr_dependency_stall_cycles;
            return timing_.jalr_dependency_stall_cycles;
        }
        return 0;
    default: s.csr_stall_cycles += d.cycles > 1 ? d.cycles - 1 : 0; return 0;
    }
}

// Jumps and mret only (a branch stays in its function): the jump's cycles, the fetch restart included,
// are its own region's; the target's region starts after them.
[[gnu::noinline]] void Ri5cyCore::jump_with_regions(uint32_t target) {
    restart_fetch(target);
    regions_->enter(target, hart_.cycles);
}

void Ri5cyCore::restart_unaligned(uint32_t target) {
    uint32_t off = target - fetch_base_;
    if (off + 1 < fetch_size_) {
        if ((fetch_ram_->data()[off] & 3) == 3) charge_unaligned_target();
    } else {
        redirected_ = true; // another region: decided at the next fetch
        fetch_line_ = ~0u;
    }
}

void Ri5cyCore::stop_on_device_error(const std::string& device, const std::string& what) {
    // The instruction stays where it is (pc is not advanced), as for a trap; its cycles are counted.
    fault_ = fault_here(TrapCause::StoreAccessFault, 0);
    fault_->device = device;
    fault_->reason = what;
}

void Ri5cyCore::charge_unaligned_target() {
    hart_.cycles += timing_.unaligned_target_cycles;
    hart_.stats.unaligned_target_stall_cycles += timing_.unaligned_target_cycles;
}

template <bool kTrace>
void Ri5cyCore::run_loop() {
    Hart& h = hart_;
    const uint32_t line_shift = icache_.line_shift();
    if (h.cycles >= h.clock.cycle_limit()) return;
    for (;;) {
        const uint32_t pc = h.pc;
        const Decoded& d = fetch(pc);
        if (d.flags & Decoded::kMem) [[unlikely]] {
            if (h.cycles >= ((d.flags & Decoded::kStrict) ? h.strict_sync_limit : h.mem_sync_limit)) {
                sync_stop_ = true;
                return;
            }
        }
        fetch_new_lines(pc, d.length, line_shift);
        if constexpr (kTrace)
            if (debug_ && debug_->before_insn(*this, pc)) {
                debug_stop_ = true;
                return;
            }
        const uint64_t start = h.cycles;
        uint64_t cycles = d.cycles;
        if (d.reads & load_rd_mask_) [[unlikely]] {
            cycles += timing_.load_use_stall_cycles;
            h.stats.load_use_stall_cycles += timing_.load_use_stall_cycles;
        }
        if (d.flags & Decoded::kDynamic) [[unlikely]]
            cycles += dynamic_cycles(d);
        // Counted before executing, so that a CSR read of mcycle or a device sees this instruction's time.
        h.cycles += cycles;
        ++h.stats.mix[d.counter_index];
        uint32_t next = d.exec(h, d, pc);
        h.x[0] = 0;
        if (d.flags & Decoded::kControl) [[unlikely]]
            if (next != pc + d.length || (d.timing == TimingClass::Branch && h.branch_taken))
                redirect(d, next);
        // The end of an active hardware loop: back to its start in zero cycles (no redirect).
        if (h.hwloop.armed) [[unlikely]]
            if (pc == h.hwloop.watch[0] || pc == h.hwloop.watch[1]) next = h.hwloop.at_end(pc, next);
        prev_rd_mask_ = (1u << d.rd) & ~1u;
        load_rd_mask_ = (d.flags & Decoded::kLoad) ? prev_rd_mask_ : 0;
        h.pc = next;
        if constexpr (kTrace)
            if (tracer_) tracer_->on_insn(h, start, pc, d);
        if (h.cycles >= h.clock.cycle_limit()) [[unlikely]] {
            // A device ended the loop (the bus said yield or wait): this instruction reaches a
            // device, so from now on it waits for strict time order (cluster cores).
            if (h.clock.stop & (CoreClock::kWait | CoreClock::kYield))
                const_cast<Decoded&>(d).flags |= Decoded::kStrict;
            return;
        }
    }
}

Fault Ri5cyCore::fault_here(TrapCause cause, uint32_t tval) const {
    const uint32_t pc = hart_.pc;
    Fault f{cause, pc, tval, 0, false};
    uint32_t bits = 0;
    if (bus_.peek(pc, 2, bits)) {
        if (insn_length(bits) == 4) {
            uint32_t hi = 0;
            if (bus_.peek(pc + 2, 2, hi)) bits |= hi << 16, f.insn_valid = true;
        } else {
            f.insn_valid = true;
        }
        f.insn_bits = bits;
    }
    return f;
}

bool Ri5cyCore::take_trap(const Trap& trap, const std::string& reason) {
    Hart& h = hart_;
    if (!h.csr.mtvec_set) {
        fault_ = fault_here(trap.cause, trap.tval);
        fault_->reason = reason;
        return false;
    }
    h.pc = enter_trap(h, static_cast<uint32_t>(trap.cause), trap.tval, h.pc);
    // The pipeline is flushed and refilled from the handler, as for a taken jump.
    h.cycles += timing_.jal_cycles;
    h.stats.trap_entry_cycles += timing_.jal_cycles;
    if (regions_) regions_->enter(h.pc, h.cycles);
    load_rd_mask_ = prev_rd_mask_ = 0;
    fetch_line_ = ~0u;
    redirected_ = true;
    return true;
}

Ri5cyCore::Stop Ri5cyCore::run(uint64_t cycle_limit) {
    Hart& h = hart_;
    h.clock.arm(cycle_limit);
    sync_stop_ = debug_stop_ = false;
    if (fault_) return Stop::Fault;
    for (;;) {
        try {
            if (tracer_ || debug_)
                run_loop<true>();
            else
                run_blocks();
            break;
        } catch (const Trap& trap) {
            if (!take_trap(trap)) return Stop::Fault;
        } catch (const MemFault& fault) {
            if (!take_trap(trap_of(fault), fault.reason)) return Stop::Fault;
        } catch (const DeviceError& e) {
            stop_on_device_error(e.kind(), e.what());
            return Stop::Fault;
        }
    }
    if (sync_stop_) return Stop::Sync;
    if (debug_stop_) return Stop::Debug;
    if (h.clock.stop & CoreClock::kWait) {
        // The load retired; its register gets the device's value at wake-up. A store that slept (a
        // DMA command word on a full queue) gets nothing: its rd, if any, is a post-increment's base.
        sleep_rd_ = load_rd_mask_ ? static_cast<uint8_t>(std::countr_zero(load_rd_mask_)) : 0;
        return Stop::Sleep;
    }
    if (h.clock.stop & CoreClock::kYield) return Stop::Yield;
    return h.clock.stop & CoreClock::kHalt ? Stop::Halted : Stop::Limit;
}

void Ri5cyCore::settle_sleep(uint64_t cycle) {
    Hart& h = hart_;
    if (!settled_) {
        if (cycle <= h.cycles) return;
        settled_ = true;
        settled_from_cycles_ = h.cycles;
        settled_from_sleep_ = h.stats.sleep_cycles;
    }
    if (cycle <= settled_from_cycles_) return;
    h.stats.sleep_cycles = settled_from_sleep_ + (cycle - settled_from_cycles_);
    h.cycles = cycle;
}

void Ri5cyCore::wake(uint64_t cycle, uint32_t value) {
    Hart& h = hart_;
    if (settled_) { // undo what a stop settled: the sleep really ends at `cycle`
        h.cycles = settled_from_cycles_;
        h.stats.sleep_cycles = settled_from_sleep_;
        settled_ = false;
    }
    if (sleep_rd_) h.x[sleep_rd_] = value;
    sleep_rd_ = 0;
    if (cycle > h.cycles) {
        h.stats.sleep_cycles += cycle - h.cycles;
        h.cycles = cycle;
    }
    ++h.stats.sleeps;
}

} // namespace gap8
