#pragma once
// The GAP8 platform parameters as typed values, filled from the validated YAML
// configuration (configs/gap8.yaml is the default; every key is documented there
// with its source in ../shared/specs/gap8.md).
#include <cstdint>

namespace gap8 {

/// One memory or peripheral window of the memory map.
struct RegionParams {
    uint32_t base = 0;
    uint32_t size_bytes = 0;
    /// Extra cycles (of the requester's clock) that an access to this region adds.
    uint32_t latency_cycles = 0;
};

/// Instruction cache geometry and refill cost.
struct IcacheParams {
    bool enabled = true;
    uint32_t size_bytes = 0;
    uint32_t ways = 0;
    uint32_t line_bytes = 0;
    /// Cycles a miss stalls the fetch while the line is refilled from L2.
    uint32_t refill_latency_cycles = 0;
};

/// RI5CY cycle costs per instruction class (gap8.md B1).
struct CoreTimingParams {
    uint32_t alu_cycles = 1;
    uint32_t mul_cycles = 1;
    uint32_t mulh_cycles = 5;
    uint32_t div_base_cycles = 3; ///< plus the divisor's leading zeros
    uint32_t div_by_zero_cycles = 35;
    uint32_t load_cycles = 1;
    uint32_t store_cycles = 1;
    uint32_t load_use_stall_cycles = 1;
    uint32_t branch_taken_cycles = 3;
    uint32_t branch_not_taken_cycles = 1;
    uint32_t jal_cycles = 2;
    uint32_t jalr_cycles = 2;
    uint32_t jalr_dependency_stall_cycles = 1;
    uint32_t csr_slow_cycles = 4; ///< mstatus, mepc, mtvec, mcause, mcycle, minstret, ...
    uint32_t csr_fast_cycles = 1; ///< every other CSR
    uint32_t fence_i_cycles = 2;
    uint32_t system_cycles = 1; ///< ecall, ebreak, mret, wfi, fence
    /// Added when control goes to a 32-bit instruction that is not word aligned (prefetch needs two fetches).
    uint32_t unaligned_target_cycles = 1;
    uint32_t mac_cycles = 1;          ///< p.mac/p.msu/p.macsN/p.mulsN
    uint32_t simd_cycles = 1;         ///< pv.* (SIMD, dot products)
    uint32_t hwloop_setup_cycles = 1; ///< lp.starti/endi/count/counti/setup/setupi
    uint32_t elw_extra_cycles = 1;    ///< p.elw costs a load plus this (L + 2 in total)
};

struct FcParams {
    uint32_t cluster_id = 32;
    uint32_t core_id = 0;
    IcacheParams icache;
    CoreTimingParams timing;
};

struct MemoryParams {
    RegionParams rom;
    RegionParams fc_tcdm;
    uint32_t fc_tcdm_alias_base = 0; ///< the FC sees its TCDM here too
    RegionParams l2;
};

struct PeripheralParams {
    RegionParams stdout_;  ///< virtual stdout (GVSoC's), one putc register per core
    RegionParams soc_ctrl; ///< APB SoC control: end of computation / exit code
    RegionParams gpio;
    RegionParams fc_timer;
    RegionParams fc_event_unit;       ///< the FC's event unit, global window
    RegionParams fc_demux_event_unit; ///< and its per-core (demux) window
};

/// The cluster event unit (eu_v3, gap8.md A4/A7). Latencies in cluster cycles.
struct EventUnitParams {
    /// A wait request (EVENT_WAIT, barrier trigger-and-wait, dispatch pop, mutex lock) reaches
    /// the event unit after this many cycles. [GVG] EU_WAKEUP_REQ_LATENCY 6 (a model value).
    uint32_t wait_request_latency_cycles = 6;
    /// From the event (or from the request, if the event was already there) to the core
    /// running again. [GVG] EU_WAKEUP_LATENCY 2 (a model value).
    uint32_t wakeup_latency_cycles = 2;
    uint32_t barriers = 16;           ///< [ARCHI] eu_v3.h
    uint32_t dispatch_fifo_depth = 8; ///< [ARCHI] EU_DISPATCH_NB_ELEM 8
    uint32_t mutexes = 1;             ///< [ARCHI] ARCHI_EU_NB_HW_MUTEX 1
};

/// The cluster DMA (MCHAN v6, gap8.md A6). Cycles are cluster cycles.
struct DmaParams {
    uint32_t counters = 16;                     ///< [GVG] MCHAN_NB_COUNTERS 16
    uint32_t max_burst_bytes = 256;             ///< [GVG] max_burst_length 256
    uint32_t max_outstanding_bursts = 8;        ///< [GVG] max_nb_ext_read_req / write_req 8
    uint32_t ext_bandwidth_bytes_per_cycle = 4; ///< [CFG] router bandwidth 4 B/cycle (A5)
    uint32_t ext_latency_cycles = 10;           ///< derived: cluster_ico 2 + L2 8 (A5)
    uint32_t l1_ports_per_direction = 2;        ///< [GVG] ports 0-1 write L1, 2-3 read L1
    uint32_t command_latency_cycles = 1;        ///< assumed: a queued command starts 1 cycle later
};

/// The cluster (gap8.md A2-A7, A11). Latencies are cluster cycles unless named otherwise.
struct ClusterParams {
    uint32_t cores = 8;
    uint32_t cluster_id = 0;
    RegionParams tcdm; ///< L1: base, size, latency of a bank access beyond the 1-cycle load
    uint32_t tcdm_banks = 16;
    uint32_t tas_offset = 0;       ///< the test-and-set alias of L1 is at tcdm.base + this
    uint32_t alias_base = 0;       ///< cluster cores also see their cluster's window [tcdm.base, +4 MiB) here
    RegionParams ctrl;             ///< cluster control unit
    RegionParams event_unit;       ///< event unit, global window
    RegionParams icache_ctrl;      ///< icache controller (enable/flush registers, accepted and ignored)
    RegionParams dma;              ///< MCHAN, global window (the FC's channel)
    RegionParams demux_event_unit; ///< per-core event unit window
    RegionParams demux_dma;        ///< per-core DMA command window
    uint32_t l2_latency_cycles = 10;         ///< cluster core -> L2 data access
    uint32_t soc_periph_latency_cycles = 10; ///< cluster core -> SoC peripherals (APB)
    uint32_t clock_crossing_cycles = 2;      ///< added to every access that leaves the cluster's clock domain
    uint32_t fc_access_latency_cycles = 9;   ///< FC -> cluster L1/peripherals, FC cycles
    uint32_t fc_clock_crossing_cycles = 2;   ///< added to FC accesses into the cluster domain, FC cycles
    uint32_t sync_window_ns = 100;           ///< FC and cluster run this far apart at most, when both run
    /// A cluster core's RAM access may run this many cycles ahead of the other cores' (device
    /// accesses: none). Bank bookings stay exact; only the arbitration order within it is by arrival.
    uint32_t sync_lookahead_cycles = 32;
    IcacheParams icache; ///< shared by the cluster cores (they use fc.timing: all nine are RI5CY v2, A1)
    EventUnitParams eu;
    DmaParams dma_engine;
};

struct ClockParams {
    double fc_mhz = 250.0;
    double cl_mhz = 175.0;
};

/// Everything the simulator builds a GAP8 from.
struct Gap8Params {
    ClockParams clocks;
    MemoryParams memory;
    PeripheralParams periph;
    FcParams fc;
    ClusterParams cluster;
};

} // namespace gap8
