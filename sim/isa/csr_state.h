#pragma once
// Machine-mode CSR state of one RI5CY core, and its performance counters.
#include <array>
#include <cstdint>

namespace gap8 {

namespace csr {
inline constexpr uint32_t kMstatus = 0x300, kMisa = 0x301, kMie = 0x304, kMtvec = 0x305;
inline constexpr uint32_t kMscratch = 0x340, kMepc = 0x341, kMcause = 0x342, kMtval = 0x343, kMip = 0x344;
inline constexpr uint32_t kMcycle = 0xB00, kMinstret = 0xB02, kMcycleh = 0xB80, kMinstreth = 0xB82;
inline constexpr uint32_t kCycle = 0xC00, kInstret = 0xC02, kCycleh = 0xC80, kInstreth = 0xC82;
inline constexpr uint32_t kMvendorid = 0xF11, kMarchid = 0xF12, kMimpid = 0xF13, kMhartid = 0xF14;
inline constexpr uint32_t kPccr0 = 0x780, kPccrAll = 0x79F, kPcer = 0x7A0, kPcmr = 0x7A1;
inline constexpr uint32_t kMstatusMie = 1u << 3, kMstatusMpie = 1u << 7, kMstatusMpp = 3u << 11;
inline constexpr uint32_t kPcmrActive = 1, kPcmrSaturate = 2;
inline constexpr unsigned kPerfEvents = 17; ///< GAP8 event numbers 0..16 (gap8.md F)
} // namespace csr

struct CsrState {
    uint32_t mstatus = csr::kMstatusMpp; // M-mode only: MPP reads as 3
    uint32_t mie = 0;
    uint32_t mtvec = 0;
    bool mtvec_set = false; ///< traps go to mtvec only once the program has written it
    uint32_t mscratch = 0, mepc = 0, mcause = 0, mtval = 0;
    uint32_t mhartid = 0;
    int64_t mcycle_offset = 0; ///< mcycle = core cycles + offset (writes move the offset)
    int64_t minstret_offset = 0;

    // RI5CY performance counters: counter n = saved[n] + (event n now - snapshot[n]) while counting.
    uint32_t pcer = 0, pcmr = 0;
    std::array<uint64_t, 31> pccr_saved{};
    std::array<uint64_t, 31> pccr_snapshot{};
};

} // namespace gap8
