#include "platform/gap8/schema.h"

#include <array>

namespace gap8 {
namespace {

using config::Param;
using config::Type;

constexpr double k_u32_max = 4294967295.0;
constexpr double k_max_latency_cycles = 1000; // far beyond any GAP8 path (gap8.md A5: at most 13)
constexpr double k_max_instr_cycles = 100;    // the slowest RI5CY instruction is div by zero, 35

constexpr Param uint_param(std::string_view path, double min, double max, std::string_view doc) {
    return {.path = path, .type = Type::UInt, .min = min, .max = max, .doc = doc};
}
constexpr Param pow2_param(std::string_view path, double min, double max, std::string_view doc) {
    return {.path = path, .type = Type::UInt, .min = min, .max = max, .doc = doc, .power_of_two = true};
}
constexpr Param mhz_param(std::string_view path, std::string_view doc) {
    return {.path = path, .type = Type::Double, .min = 1, .max = 1000, .doc = doc};
}
constexpr Param bool_param(std::string_view path, std::string_view doc) {
    return {.path = path, .type = Type::Bool, .doc = doc};
}
constexpr Param base(std::string_view path, std::string_view doc) {
    return uint_param(path, 0, k_u32_max, doc);
}
constexpr Param size(std::string_view path, std::string_view doc) {
    return uint_param(path, 1, k_u32_max, doc);
}
constexpr Param latency(std::string_view path, std::string_view doc) {
    return uint_param(path, 0, k_max_latency_cycles, doc);
}
constexpr Param cycles(std::string_view path, std::string_view doc) {
    return uint_param(path, 1, k_max_instr_cycles, doc);
}
constexpr Param stall(std::string_view path, std::string_view doc) {
    return uint_param(path, 0, k_max_instr_cycles, doc);
}

// Docs are one line: meaning, unit, source (configs/gap8.yaml has the longer story).
constexpr std::array k_schema = {
    mhz_param("clocks.fc_mhz", "FC / SoC clock, MHz; [SDK] max 250 at 1.2 V (A10)"),
    mhz_param("clocks.cl_mhz", "cluster clock, MHz; [SDK] max 175 at 1.2 V (A10)"),

    base("memory.rom.base", "boot ROM base address; [CFG] gap.json (A3)"),
    size("memory.rom.size_bytes", "boot ROM size, bytes; [CFG] 8 KiB (A3)"),
    latency("memory.rom.latency_cycles", "extra FC cycles per ROM access; assumed = L2 path (ll_ico 8)"),
    base("memory.fc_tcdm.base", "FC TCDM base address; [ARCHI] memory_map.h (A3)"),
    size("memory.fc_tcdm.size_bytes",
         "FC TCDM size, bytes; [ARCHI] 16 KiB (SDK doc 8 KB; GVSoC window 64 KiB)"),
    latency("memory.fc_tcdm.latency_cycles",
            "extra FC cycles per FC TCDM access; [CFG] fc_data_ico latency 0"),
    base("memory.fc_tcdm.alias_base", "where the FC also sees its TCDM; [CFG] fc_ico/alias (A3)"),
    base("memory.l2.base", "L2 base address; [ARCHI] [CFG] (A3)"),
    size("memory.l2.size_bytes", "L2 size, bytes; [ARCHI] ARCHI_L2_SIZE 512 KiB (A2)"),
    latency("memory.l2.latency_cycles",
            "extra FC cycles per L2 data access; [CFG] ll_ico -> l2 latency 8 (A5)"),

    base("periph.stdout.base", "virtual stdout (GVSoC) base address; [CFG] (A3)"),
    size("periph.stdout.size_bytes", "virtual stdout window, bytes; [CFG] (A3)"),
    latency("periph.stdout.latency_cycles", "extra FC cycles per access; [CFG] apb_ico latency 8 (A5)"),
    base("periph.soc_ctrl.base", "APB SoC control base address; [CFG] (A3)"),
    size("periph.soc_ctrl.size_bytes", "APB SoC control window, bytes; [CFG] (A3)"),
    latency("periph.soc_ctrl.latency_cycles", "extra FC cycles per access; [CFG] apb_ico latency 8 (A5)"),
    base("periph.gpio.base", "GPIO base address; [CFG] [ARCHI] (A3)"),
    size("periph.gpio.size_bytes", "GPIO window, bytes; [CFG] (A3)"),
    latency("periph.gpio.latency_cycles", "extra FC cycles per access; [CFG] apb_ico latency 8 (A5)"),
    base("periph.fc_timer.base", "FC timer base address; [ARCHI] [CFG] (A3)"),
    size("periph.fc_timer.size_bytes",
         "FC timer window, bytes; derived: FC event unit starts 0x400 later (A3)"),
    latency("periph.fc_timer.latency_cycles",
            "extra FC cycles per access; FC-private, fc_ico router default 0"),

    base("periph.fc_event_unit.base", "FC event unit base address; [CFG] fc_eu (A3)"),
    size("periph.fc_event_unit.size_bytes", "FC event unit window, bytes; [CFG] (A3)"),
    latency("periph.fc_event_unit.latency_cycles",
            "extra FC cycles per access; FC-private, router default 0"),
    base("periph.fc_demux_event_unit.base", "FC event unit demux window; [CFG] (A3)"),
    size("periph.fc_demux_event_unit.size_bytes", "FC event unit demux window, bytes; eu v3 core area (A4)"),
    latency("periph.fc_demux_event_unit.latency_cycles", "extra FC cycles per access; router default 0"),

    uint_param("fc.cluster_id", 0, 63,
               "FC cluster ID (6 bits of the stdout offset); [ARCHI] ARCHI_FC_CID 32 (A1)"),
    uint_param("fc.core_id", 0, 15, "FC core ID (4 bits of the stdout offset); [SDK-doc] 0 (A1)"),
    bool_param("fc.icache.enabled", "FC instruction cache on; [CFG] the FC has an icache (A2)"),
    pow2_param("fc.icache.size_bytes", 16, 1 << 20,
               "FC icache size, bytes; [CFG] 1 KiB ([SDK-doc] says 4 KB)"),
    pow2_param("fc.icache.ways", 1, 64, "FC icache associativity, ways; [CFG] nb_ways 4 (A2)"),
    pow2_param("fc.icache.line_bytes", 4, 1024, "FC icache line, bytes; [CFG] 16 (A2)"),
    latency("fc.icache.refill_latency_cycles",
            "FC cycles a miss stalls fetch; derived: fc_fetch_ico 5 + L2 8 (A5)"),

    cycles("fc.timing.alu_cycles", "ALU / integer instruction, cycles; [CV32] 1 (B1)"),
    cycles("fc.timing.mul_cycles", "mul, cycles; [CV32] 1 (GVSoC: 2 if the result is used next) (B1)"),
    cycles("fc.timing.mulh_cycles", "mulh/mulhsu/mulhu, cycles; [CV32] [GVP] 5 (B1)"),
    cycles("fc.timing.div_base_cycles", "div/rem, cycles before adding clz(divisor); [CV32] [GVP] 3 (B1)"),
    cycles("fc.timing.div_by_zero_cycles", "div/rem by zero, cycles; [CV32] [GVP] 35 (B1)"),
    cycles("fc.timing.load_cycles", "aligned load, cycles (plus the region latency); [CV32] [GVP] 1 (B1)"),
    cycles("fc.timing.store_cycles", "aligned store, cycles (plus the region latency); [CV32] 1 (B1)"),
    stall("fc.timing.load_use_stall_cycles",
          "stall when the next instruction uses a load result; [CV32] [GVP] 1"),
    cycles("fc.timing.branch_taken_cycles", "taken branch, cycles; [CV32] [GVP] 3 (B1)"),
    cycles("fc.timing.branch_not_taken_cycles", "branch not taken, cycles; [CV32] 1 (B1)"),
    cycles("fc.timing.jal_cycles", "jal, cycles; [CV32] 2 (B1)"),
    cycles("fc.timing.jalr_cycles", "jalr, cycles; [CV32] 2 (jumps resolve in ID) (B1)"),
    stall("fc.timing.jalr_dependency_stall_cycles",
          "jalr stall if rs1 is written just before; [CV32] [GVP] 1"),
    cycles("fc.timing.csr_slow_cycles",
           "mstatus/mepc/mtvec/mcause/mcycle/minstret/... access, cycles; [CV32] 4"),
    cycles("fc.timing.csr_fast_cycles", "any other CSR access, cycles; [CV32] 1 (B1)"),
    cycles("fc.timing.fence_i_cycles", "fence.i, cycles; [CV32] 2 (B1)"),
    cycles("fc.timing.system_cycles", "ecall/ebreak/mret/wfi/fence, cycles; assumed 1 (not in B1)"),
    cycles("fc.timing.unaligned_target_cycles", "extra cycles when a jump, taken branch or mret lands on a "
                                                "32-bit instruction that is not word aligned; "
                                                "[CV32] jal 2 -> 3, taken branch 3 -> 4 (B1)"),
    cycles("fc.timing.mac_cycles",
           "p.mac/p.msu/p.macsN/p.mulsN, cycles; [CV32] single-cycle multiplier (B1)"),
    cycles("fc.timing.simd_cycles", "packed SIMD pv.* incl. dot products, cycles; [CV32] [GVG] 1 (B1)"),
    cycles("fc.timing.hwloop_setup_cycles", "lp.* hardware-loop set-up, cycles; [CV32] 1 (B2)"),
    stall("fc.timing.elw_extra_cycles",
          "p.elw costs a load plus this: L + 2 in total; [GVP] elw calibration (A7, B1)"),

    uint_param("cluster.cores", 1, 8, "cluster cores; [SDK-doc] 8 (A1)"),
    uint_param("cluster.cluster_id", 0, 31, "cluster ID of the cluster cores; [SDK-doc] 0 (A1)"),
    base("cluster.tcdm.base", "cluster L1 (TCDM) base address; [CFG] [ARCHI] (A3)"),
    size("cluster.tcdm.size_bytes", "cluster L1 size, bytes; [ARCHI] 64 KiB (A2)"),
    latency("cluster.tcdm.latency_cycles", "extra cluster cycles per L1 access; [SDK-doc] single cycle (A2)"),
    pow2_param("cluster.tcdm.banks", 1, 64, "L1 banks, word-interleaved; [CFG] 16 (A2)"),
    base("cluster.tcdm.tas_offset", "test-and-set alias offset from the L1 base; [ARCHI] bit 20 (A2)"),
    base("cluster.alias_base", "where cluster cores also see their cluster window; [CFG] 0 (A3)"),
    base("cluster.ctrl.base", "cluster control unit base; [CFG] (A3)"),
    size("cluster.ctrl.size_bytes", "cluster control unit window, bytes; [CFG] (A3)"),
    latency("cluster.ctrl.latency_cycles", "extra cluster cycles per access; [CFG] router 0 (A5)"),
    base("cluster.event_unit.base", "event unit global window; [CFG] (A3)"),
    size("cluster.event_unit.size_bytes", "event unit global window, bytes; [CFG] (A3)"),
    latency("cluster.event_unit.latency_cycles", "extra cluster cycles per access; [CFG] router 0 (A5)"),
    latency("cluster.event_unit.wait_request_latency_cycles",
            "cycles for a wait request to reach the event unit; [GVG] model value 6 (A7)"),
    latency("cluster.event_unit.wakeup_latency_cycles",
            "cycles from the event to the core running; [GVG] model value 2 (A7)"),
    uint_param("cluster.event_unit.barriers", 1, 16, "hardware barriers; [ARCHI] 16 (A7)"),
    uint_param("cluster.event_unit.dispatch_fifo_depth", 1, 64, "dispatch FIFO elements; [ARCHI] 8 (A4)"),
    uint_param("cluster.event_unit.mutexes", 1, 16, "hardware mutexes; [ARCHI] 1 (A4)"),
    base("cluster.icache_ctrl.base", "icache controller base; [CFG] (A3)"),
    size("cluster.icache_ctrl.size_bytes", "icache controller window, bytes; [CFG] (A3)"),
    latency("cluster.icache_ctrl.latency_cycles", "extra cluster cycles per access; [CFG] router 0 (A5)"),
    base("cluster.dma.base", "MCHAN global window; [CFG] (A3)"),
    size("cluster.dma.size_bytes", "MCHAN global window, bytes; [CFG] (A3)"),
    latency("cluster.dma.latency_cycles", "extra cluster cycles per access; [CFG] router 0 (A5)"),
    uint_param("cluster.dma.counters", 1, 16, "DMA transfer counters; [GVG] 16 (A6)"),
    uint_param("cluster.dma.max_burst_bytes", 4, 65536, "DMA burst, bytes; [GVG] 256 (A6)"),
    uint_param("cluster.dma.max_outstanding_bursts", 1, 64, "L2 bursts in flight; [GVG] 8 (A6)"),
    uint_param("cluster.dma.ext_bandwidth_bytes_per_cycle", 1, 64,
               "DMA L2-side bandwidth, B/cycle; [CFG] 4 (A5)"),
    latency("cluster.dma.ext_latency_cycles", "DMA L2-side latency, cycles; derived 2 + 8 (A5)"),
    uint_param("cluster.dma.l1_ports_per_direction", 1, 8, "DMA L1 ports per direction; [GVG] 2 (A6)"),
    latency("cluster.dma.command_latency_cycles", "cycles from a queued command to its start; assumed 1"),
    base("cluster.demux_event_unit.base", "per-core event unit window; [CFG] [ARCHI] (A3)"),
    size("cluster.demux_event_unit.size_bytes", "per-core event unit window, bytes; [CFG] (A3)"),
    latency("cluster.demux_event_unit.latency_cycles", "extra cluster cycles per access; [CFG] router 0"),
    base("cluster.demux_dma.base", "per-core DMA window; [CFG] [ARCHI] (A3)"),
    size("cluster.demux_dma.size_bytes", "per-core DMA window, bytes; [CFG] (A3)"),
    latency("cluster.demux_dma.latency_cycles", "extra cluster cycles per access; [CFG] router 0"),
    latency("cluster.l2_latency_cycles",
            "cluster core -> L2, cluster cycles; derived cluster_ico 2 + 8 (A5)"),
    latency("cluster.soc_periph_latency_cycles", "cluster core -> APB, cluster cycles; derived 2 + 8 (A5)"),
    latency("cluster.clock_crossing_cycles", "added to cluster accesses leaving the domain; assumed 2"),
    latency("cluster.fc_access_latency_cycles",
            "FC -> cluster L1/peripherals, FC cycles; [CFG] axi_ico 9 (A5)"),
    latency("cluster.fc_clock_crossing_cycles",
            "added to FC accesses into the cluster, FC cycles; assumed 2"),
    uint_param("cluster.sync_window_ns", 1, 1000000,
               "FC and cluster run at most this far apart, ns (simulator)"),
    uint_param("cluster.sync_lookahead_cycles", 0, 100,
               "cycles a core's RAM access may run ahead of the others (simulator; 0: strict order)"),
    bool_param("cluster.icache.enabled", "cluster instruction cache on; [CFG] (A2)"),
    pow2_param("cluster.icache.size_bytes", 16, 1 << 20,
               "cluster icache, bytes; [CFG] 4 KiB ([SDK-doc] 16 KB)"),
    pow2_param("cluster.icache.ways", 1, 64, "cluster icache ways; [CFG] 4 (A2)"),
    pow2_param("cluster.icache.line_bytes", 4, 1024, "cluster icache line, bytes; [CFG] 16 (A2)"),
    latency("cluster.icache.refill_latency_cycles", "cluster cycles a miss stalls; derived 2 + 8 (A2, A5)"),
};

} // namespace

std::span<const config::Param> schema() { return k_schema; }

} // namespace gap8
