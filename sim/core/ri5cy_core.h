#pragma once
// A RI5CY core: fetch through the instruction cache and the decode cache, execute
// back to back, add the cycles of the timing table and of the memory system.
// Traps are caught here, in one place.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sim/core/block_cache.h"
#include "sim/core/code_regions.h"
#include "sim/core/core_timing_params.h"
#include "sim/core/region_clock.h"
#include "sim/isa/hart.h"
#include "sim/isa/trap.h"
#include "sim/mem/bus.h"
#include "sim/mem/icache.h"

namespace gap8 {

/// What stopped the core: an unhandled trap, or a device that refused its request in words.
struct Fault {
    TrapCause cause;
    uint32_t pc;
    uint32_t tval;
    uint32_t insn_bits; ///< the instruction at pc (0 if it could not be fetched)
    bool insn_valid;    ///< false when pc itself could not be fetched
    /// For an access fault: what is at tval when something is ("is in rom, which is read-only"); for a
    /// device fault: what was wrong with the request. Empty for a plain "nothing mapped there".
    std::string reason = {};
    /// Non-empty for a device fault, not a RISC-V trap (`cause` and `tval` mean nothing then): what
    /// refused the request, e.g. "dma" for a bad DMA command (DeviceError). The instruction at pc made it.
    std::string device = {};

    bool is_device_fault() const { return !device.empty(); }
};

/// Receives every executed instruction when tracing is on (the slow loop).
class InsnTracer {
  public:
    virtual ~InsnTracer() = default;
    virtual void on_insn(const Hart& hart, uint64_t start_cycle, uint32_t pc, const Decoded& insn) = 0;
};

class Ri5cyCore;

/// A debugger's view of a core (sim/debug/): while set, the core takes the slow loop and calls it before
/// every instruction it is about to execute (after the sync-limit test, so once per instruction).
class CoreDebug {
  public:
    virtual ~CoreDebug() = default;
    /// Before the instruction at `pc`; may block while the debugger serves its client. True ends the run
    /// loop before the instruction (pc unchanged): run() returns Stop::Debug.
    virtual bool before_insn(Ri5cyCore& core, uint32_t pc) = 0;
};

class Ri5cyCore {
  public:
    /// `icache` may be shared by several cores (the cluster's); it must outlive the core.
    Ri5cyCore(std::string name, Bus& bus, const CoreTimingParams& timing, Icache& icache, uint32_t hart_id);

    const std::string& name() const { return name_; }
    Hart& hart() { return hart_; }
    const Hart& hart() const { return hart_; }
    Icache& icache() { return icache_; }

    /// Sets the pc and clears the register file (the cycle count is kept).
    void reset(uint32_t pc);
    /// What FETCH_EN does: reset(pc), and the cycle count moves on to `cycle` if it is earlier. On the
    /// first start (no instruction executed yet) the code regions count from there.
    void start(uint32_t pc, uint64_t cycle);

    /// Attributes this core's cycles to `table`'s regions from now on (nullptr: no more), every region
    /// at 0; `table` must outlive the core or the next call. Off the hot path: looked up on jumps only.
    void set_code_regions(const CodeRegions* table);
    /// The cycles by region, or nullptr without a table.
    const RegionClock* region_clock() const { return regions_.get(); }

    enum class Stop {
        Limit,  ///< the cycle count reached the limit
        Halted, ///< the run is over (a device or tohost ended it)
        Fault,  ///< a trap the program does not handle
        Sleep,  ///< a load or store asked a device to wait (p.elw; a DMA word, queue full): call wake()
        Yield,  ///< a device access that the scheduler must see before this core goes on
        Sync,   ///< the next instruction accesses memory at or after hart().mem_sync_limit
        Debug,  ///< the debugger ended the run before the instruction at pc (CoreDebug::before_insn)
    };
    /// Executes until one of the Stop reasons.
    Stop run(uint64_t cycle_limit);
    const std::optional<Fault>& fault() const { return fault_; }

    /// Resumes a core that stopped with Stop::Sleep at `cycle` (if later than now): the load
    /// that slept returns `value`; the cycles in between count as sleeping.
    void wake(uint64_t cycle, uint32_t value);
    /// While asleep: counts the cycles up to `cycle` as asleep (what a report at a stop shows). A
    /// wake() at an earlier cycle takes them back, so a resumed run is the same as one that never stopped.
    void settle_sleep(uint64_t cycle);
    /// Its cycle count without what settle_sleep() added: where it fell asleep, while it sleeps.
    uint64_t awake_cycles() const { return settled_ ? settled_from_cycles_ : hart_.cycles; }
    /// While asleep: its sleep cycles if it slept up to `cycle`.
    uint64_t sleep_cycles_until(uint64_t cycle) const {
        const uint64_t base = settled_ ? settled_from_sleep_ : hart_.stats.sleep_cycles;
        const uint64_t from = awake_cycles();
        return base + (cycle > from ? cycle - from : 0);
    }
    Bus& bus() const { return bus_; }

    void set_tracer(InsnTracer* tracer) { tracer_ = tracer; }
    /// Installs a debugger (nullptr: none); the core then runs the slow loop.
    void set_debug(CoreDebug* debug) { debug_ = debug; }

  private:
    /// The per-instruction loop: every check at every instruction (taken with a tracer).
    template <bool kTrace>
    void run_loop();
    /// The block loop (block_loop.cpp): the same rules, checked only where they can apply.
    void run_blocks();
    /// The block at `pc`, built or rebuilt if needed; `from` is the block that ran just before (or nullptr).
    Block& block_at(uint32_t pc, Block* from);
    void build_block(Block& block);
    /// The hazard state a block entry leaves for the next instruction.
    void set_hazards(const BlockEntry& e) {
        prev_rd_mask_ = e.rd_mask;
        load_rd_mask_ = e.load_mask;
    }
    void load_use_stall() {
        hart_.cycles += timing_.load_use_stall_cycles;
        hart_.stats.load_use_stall_cycles += timing_.load_use_stall_cycles;
    }
    Decoded& fetch(uint32_t pc);
    void switch_fetch_region(uint32_t pc);
    void decode_into(Decoded& slot, uint32_t pc);
    void fetch_lines(uint32_t pc, uint32_t length);
    /// fetch_lines() if the instruction at `pc` reaches a line other than the last one fetched, with its
    /// common case inline: one new line, a ready hit on the most recent way of its set (Icache::hit_ready).
    [[gnu::always_inline]] void fetch_new_lines(uint32_t pc, uint32_t length, uint32_t line_shift) {
        const uint32_t first = pc >> line_shift, last = (pc + length - 1) >> line_shift;
        if (!((first ^ fetch_line_) | (last ^ fetch_line_))) return;
        if (!redirected_ && (first == last || first == fetch_line_)) [[likely]] {
            if (!fetch_cached_) {
                fetch_line_ = last;
                return;
            }
            if (icache_.hit_ready(last, hart_.cycles)) {
                fetch_line_ = last;
                return;
            }
        }
        fetch_lines(pc, length);
    }
    uint32_t dynamic_cycles(const Decoded& insn);
    /// After a taken branch, a jump, mret or a trap: the taken-branch cost and a fetch restart. Always
    /// inlined into the run loops: with the code-region test GCC left it out of line, which cost int_bench
    /// 0.36 % more host instructions (callgrind). The code-region path itself is out of line.
    [[gnu::always_inline]] void redirect(const Decoded& d, uint32_t target) {
        if (d.timing == TimingClass::Branch) {
            hart_.cycles += d.taken_extra;
            ++hart_.stats.branches_taken;
            hart_.stats.branch_taken_stall_cycles += d.taken_extra;
        } else if (regions_) [[unlikely]] {
            jump_with_regions(target);
            return;
        }
        restart_fetch(target);
    }
    void restart_fetch(uint32_t target) {
        // The fetch restarts at the target and needs two fetches if the instruction
        // there is a 32-bit one that is not word aligned.
        if (!(target & 2)) return;
        restart_unaligned(target);
    }
    void restart_unaligned(uint32_t target);
    /// redirect() for a jump or mret while a code-region table is installed.
    void jump_with_regions(uint32_t target);
    void charge_unaligned_target();
    bool take_trap(const Trap& trap, const std::string& reason = {});
    /// Stops the core on a request a device refused (no trap handler runs).
    void stop_on_device_error(const std::string& device, const std::string& what);
    /// The fault at the current pc, with the instruction there if it can be read.
    Fault fault_here(TrapCause cause, uint32_t tval) const;

    std::string name_;
    Hart hart_;
    Bus& bus_;
    CoreTimingParams timing_;
    Icache& icache_;
    InsnTracer* tracer_ = nullptr;
    CoreDebug* debug_ = nullptr;
    std::optional<Fault> fault_;
    std::unique_ptr<RegionClock> regions_; ///< nullptr unless a code-region table is installed

    // Fetch state: the RAM region code currently comes from, and the last line fetched.
    uint32_t fetch_base_ = 0, fetch_size_ = 0;
    Ram* fetch_ram_ = nullptr;
    Decoded* fetch_cache_ = nullptr;
    const uint64_t* fetch_generation_ = nullptr; ///< the decode cache's (DecodeCache::generation)
    bool fetch_cached_ = false;
    uint32_t fetch_line_ = ~0u;
    bool redirected_ = false; ///< the next fetch is the target of a control transfer

    // Hazard state left by the previous instruction.
    uint32_t load_rd_mask_ = 0; ///< 1 << rd of a load just executed
    uint32_t prev_rd_mask_ = 0; ///< 1 << rd of the previous instruction

    BlockCache blocks_;
    bool sync_stop_ = false;  ///< the last run() stopped before a memory access (Stop::Sync)
    bool debug_stop_ = false; ///< the debugger ended the last run() (Stop::Debug)
    uint8_t sleep_rd_ = 0;    ///< the register of the load that is sleeping
    bool settled_ = false;    ///< settle_sleep() moved the cycles on while asleep
    uint64_t settled_from_cycles_ = 0, settled_from_sleep_ = 0; ///< cycles and sleep_cycles before it
};

} // namespace gap8
