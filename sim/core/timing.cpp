#include "sim/core/timing.h"

#include <algorithm>

#include "sim/isa/csr_state.h"
#include "sim/isa/mix_slots.h"

namespace gap8 {

bool csr_is_slow(uint32_t n) {
    // CV32E40P manual: mstatus, mepc, mtvec, mcause, mcycle, minstret, mhpm*, dcsr, dpc, dscratch.
    switch (n) {
    case csr::kMstatus:
    case csr::kMepc:
    case csr::kMtvec:
    case csr::kMcause:
    case csr::kMcycle:
    case csr::kMinstret:
    case csr::kMcycleh:
    case csr::kMinstreth:
    case 0x7B0:                                                               // dcsr
    case 0x7B1:                                                               // dpc
    case 0x7B2:                                                               // dscratch0
    case 0x7B3: return true;                                                  // dscratch1
    default: return (n >= 0xB03 && n <= 0xB1F) || (n >= 0xB83 && n <= 0xB9F); // mhpmcounter*
    }
}

void bind_timing(Decoded& d, const CoreTimingParams& t) {
    auto cycles = [](uint32_t v) { return static_cast<uint8_t>(std::min<uint32_t>(v, 255)); };
    d.flags = 0;
    d.taken_extra = 0;
    switch (d.timing) {
    case TimingClass::Alu: d.cycles = cycles(t.alu_cycles); break;
    case TimingClass::Mul: d.cycles = cycles(t.mul_cycles); break;
    case TimingClass::Mulh: d.cycles = cycles(t.mulh_cycles), d.flags |= Decoded::kDynamic; break;
    case TimingClass::Div:
        d.cycles = 0, d.flags |= Decoded::kDynamic;
        break; // 3 + clz(divisor): computed per execution
    case TimingClass::Load:
        d.cycles = cycles(t.load_cycles);
        d.flags |= Decoded::kLoad | Decoded::kMem;
        break;
    case TimingClass::Store: d.cycles = cycles(t.store_cycles), d.flags |= Decoded::kMem; break;
    case TimingClass::Branch:
        d.cycles = cycles(t.branch_not_taken_cycles);
        d.taken_extra =
            cycles(t.branch_taken_cycles - std::min(t.branch_taken_cycles, t.branch_not_taken_cycles));
        d.flags |= Decoded::kControl;
        break;
    case TimingClass::Jal:
        d.cycles = cycles(t.jal_cycles), d.flags |= Decoded::kDynamic | Decoded::kControl;
        break;
    case TimingClass::Jalr:
        d.cycles = cycles(t.jalr_cycles), d.flags |= Decoded::kDynamic | Decoded::kControl;
        break;
    case TimingClass::Csr:
        d.cycles = cycles(csr_is_slow(static_cast<uint32_t>(d.imm)) ? t.csr_slow_cycles : t.csr_fast_cycles);
        d.flags |= Decoded::kDynamic;
        break;
    case TimingClass::FenceI: d.cycles = cycles(t.fence_i_cycles), d.flags |= Decoded::kDynamic; break;
    case TimingClass::System:
        d.cycles = cycles(t.system_cycles), d.flags |= Decoded::kDynamic | Decoded::kControl;
        break;
    case TimingClass::Mac: d.cycles = cycles(t.mac_cycles); break;
    case TimingClass::Simd: d.cycles = cycles(t.simd_cycles); break;
    case TimingClass::HwLoop: d.cycles = cycles(t.hwloop_setup_cycles); break;
    case TimingClass::Elw:
        d.cycles = cycles(t.load_cycles + t.elw_extra_cycles);
        d.flags |= Decoded::kLoad | Decoded::kMem | Decoded::kDynamic | Decoded::kStrict;
        break;
    case TimingClass::Count: break;
    }
    d.counter_index = static_cast<uint8_t>(mix_slot_of(d.spec, d.timing) * 2 + (d.length == 2 ? 1 : 0));
}

} // namespace gap8
