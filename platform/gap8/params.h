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
};

} // namespace gap8
