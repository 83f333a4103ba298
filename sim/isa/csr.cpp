// Machine-mode CSRs of RI5CY as GAP8 has them, and the performance counters.
#include <bit>

#include "sim/isa/hart.h"
#include "sim/isa/trap.h"

namespace gap8 {

namespace {

constexpr uint32_t kMisaRv32imcx = (1u << 30) | (1u << 2) | (1u << 8) | (1u << 12) | (1u << 23); // C I M X

[[noreturn]] void illegal(uint32_t insn_bits) { throw Trap{TrapCause::IllegalInstruction, insn_bits}; }

uint64_t bus_sum(Hart& h, bool external_only, bool stores, bool stall_cycles) {
    uint64_t n = 0;
    for (const Region& r : h.bus->regions()) {
        if (external_only && !r.external) continue;
        if (stall_cycles)
            n += stores ? r.stats.store_stall_cycles : r.stats.load_stall_cycles;
        else
            n += stores ? r.stats.stores : r.stats.loads;
    }
    return n;
}

bool counting(const CsrState& c, unsigned n) { return (c.pcmr & csr::kPcmrActive) && ((c.pcer >> n) & 1); }

uint64_t pccr_value(Hart& h, unsigned n) {
    CsrState& c = h.csr;
    uint64_t v = c.pccr_saved[n];
    if (n < csr::kPerfEvents && counting(c, n)) v += perf_event_count(h, n) - c.pccr_snapshot[n];
    if ((c.pcmr & csr::kPcmrSaturate) && v > 0xFFFFFFFFull) v = 0xFFFFFFFFull;
    return v;
}

/// Folds the running counts into pccr_saved and takes new snapshots; called before
/// anything that changes which events are counted.
void pccr_fold(Hart& h) {
    CsrState& c = h.csr;
    for (unsigned n = 0; n < csr::kPerfEvents; ++n) {
        c.pccr_saved[n] = pccr_value(h, n);
        c.pccr_snapshot[n] = perf_event_count(h, n);
    }
}

} // namespace

uint64_t perf_event_count(Hart& h, unsigned event) {
    const CoreStats& s = h.stats;
    switch (event) {
    case 0: return h.cycles;
    case 1: return s.instructions();
    case 2: return s.load_use_stall_cycles;
    case 3: return s.jalr_dependency_stall_cycles;
    case 4: return s.icache_stall_cycles;
    case 5: return bus_sum(h, false, false, false);
    case 6: return bus_sum(h, false, true, false);
    case 7: return s.of_class(TimingClass::Jal) + s.of_class(TimingClass::Jalr);
    case 8: return s.of_class(TimingClass::Branch);
    case 9: return s.branches_taken;
    case 10: return s.compressed();
    case 11: return s.sleep_cycles; // cycles waiting on the event unit
    case 12: return bus_sum(h, true, false, false);
    case 13: return bus_sum(h, true, true, false);
    case 14: return bus_sum(h, true, false, true);
    case 15: return bus_sum(h, true, true, true);
    case 16: { // cycles lost to TCDM bank contention (0 on the FC: it has no banked TCDM)
        uint64_t n = 0;
        for (const Region& r : h.bus->regions())
            n += r.stats.contention_cycles;
        return n;
    }
    default: return 0;
    }
}

uint32_t csr_read(Hart& h, uint32_t n, uint32_t insn_bits) {
    CsrState& c = h.csr;
    uint64_t cycles = h.cycles + c.mcycle_offset;
    // The reading instruction is already counted; a CSR read sees the count before it retires.
    uint64_t instret = h.stats.instructions() - 1 + c.minstret_offset;
    switch (n) {
    case csr::kMstatus: return c.mstatus;
    case csr::kMisa: return kMisaRv32imcx;
    case csr::kMie: return c.mie;
    case csr::kMip: return 0;
    case csr::kMtvec: return c.mtvec;
    case csr::kMscratch: return c.mscratch;
    case csr::kMepc: return c.mepc;
    case csr::kMcause: return c.mcause;
    case csr::kMtval: return c.mtval;
    case csr::kMhartid: return c.mhartid;
    case csr::kMvendorid:
    case csr::kMarchid:
    case csr::kMimpid: return 0;
    case csr::kMcycle:
    case csr::kCycle: return static_cast<uint32_t>(cycles);
    case csr::kMcycleh:
    case csr::kCycleh: return static_cast<uint32_t>(cycles >> 32);
    case csr::kMinstret:
    case csr::kInstret: return static_cast<uint32_t>(instret);
    case csr::kMinstreth:
    case csr::kInstreth: return static_cast<uint32_t>(instret >> 32);
    case csr::kPcer: return c.pcer;
    case csr::kPcmr: return c.pcmr;
    default:
        if (n >= csr::kPccr0 && n < csr::kPccrAll)
            return static_cast<uint32_t>(pccr_value(h, n - csr::kPccr0));
        if (n == csr::kPccrAll) return 0;
        illegal(insn_bits);
    }
}

void csr_write(Hart& h, uint32_t n, uint32_t v, uint32_t insn_bits) {
    CsrState& c = h.csr;
    if ((n >> 10) == 3) illegal(insn_bits); // read-only range 0xC00-0xFFF
    switch (n) {
    case csr::kMstatus: c.mstatus = (v & (csr::kMstatusMie | csr::kMstatusMpie)) | csr::kMstatusMpp; return;
    case csr::kMisa: return; // WARL: not writable
    case csr::kMie: c.mie = v; return;
    case csr::kMip: return;
    case csr::kMtvec:
        c.mtvec = v & ~2u; // direct (0) or vectored (1) mode
        c.mtvec_set = true;
        return;
    case csr::kMscratch: c.mscratch = v; return;
    case csr::kMepc: c.mepc = v & ~1u; return;
    case csr::kMcause: c.mcause = v; return;
    case csr::kMtval: c.mtval = v; return;
    case csr::kMcycle: {
        uint64_t now = h.cycles + c.mcycle_offset;
        c.mcycle_offset += int64_t((now & ~0xFFFFFFFFull) | v) - int64_t(now);
        return;
    }
    case csr::kMcycleh: {
        uint64_t now = h.cycles + c.mcycle_offset;
        c.mcycle_offset += int64_t((uint64_t(v) << 32) | (now & 0xFFFFFFFFull)) - int64_t(now);
        return;
    }
    case csr::kMinstret: {
        uint64_t now = h.stats.instructions() + c.minstret_offset;
        c.minstret_offset += int64_t((now & ~0xFFFFFFFFull) | v) - int64_t(now);
        return;
    }
    case csr::kMinstreth: {
        uint64_t now = h.stats.instructions() + c.minstret_offset;
        c.minstret_offset += int64_t((uint64_t(v) << 32) | (now & 0xFFFFFFFFull)) - int64_t(now);
        return;
    }
    case csr::kPcer:
        pccr_fold(h);
        c.pcer = v;
        return;
    case csr::kPcmr:
        pccr_fold(h);
        c.pcmr = v & (csr::kPcmrActive | csr::kPcmrSaturate);
        return;
    default:
        if (n >= csr::kPccr0 && n <= csr::kPccrAll) {
            pccr_fold(h);
            if (n == csr::kPccrAll)
                c.pccr_saved.fill(v);
            else
                c.pccr_saved[n - csr::kPccr0] = v;
            return;
        }
        illegal(insn_bits);
    }
}

uint32_t enter_trap(Hart& h, uint32_t cause, uint32_t tval, uint32_t pc) {
    CsrState& c = h.csr;
    c.mepc = pc;
    c.mcause = cause;
    c.mtval = tval;
    uint32_t mie = c.mstatus & csr::kMstatusMie;
    c.mstatus = (c.mstatus & ~(csr::kMstatusMie | csr::kMstatusMpie)) | (mie ? csr::kMstatusMpie : 0);
    ++h.stats.traps;
    return c.mtvec & ~3u; // synchronous exceptions always go to the base
}

uint32_t leave_trap(Hart& h) {
    CsrState& c = h.csr;
    uint32_t mpie = c.mstatus & csr::kMstatusMpie;
    c.mstatus = (c.mstatus & ~csr::kMstatusMie) | (mpie ? csr::kMstatusMie : 0) | csr::kMstatusMpie;
    return c.mepc;
}

} // namespace gap8
