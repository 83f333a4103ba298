#pragma once
// The RI5CY timing table (gap8.md B1): what each instruction class costs. The FC and the
// cluster cores each have one (configs/gap8.yaml fc.timing, cluster.timing).
#include <cstdint>

namespace gap8 {

/// RI5CY cycle costs per instruction class (gap8.md B1). Zero until loaded from the
/// configuration (the values are in configs/gap8.yaml, not here).
struct CoreTimingParams {
    uint32_t alu_cycles = 0;
    uint32_t mul_cycles = 0;
    uint32_t mulh_cycles = 0;
    uint32_t div_base_cycles = 0; ///< plus the divisor's leading zeros
    uint32_t div_by_zero_cycles = 0;
    uint32_t load_cycles = 0;
    uint32_t store_cycles = 0;
    uint32_t load_use_stall_cycles = 0;
    uint32_t branch_taken_cycles = 0;
    uint32_t branch_not_taken_cycles = 0;
    uint32_t jal_cycles = 0;
    uint32_t jalr_cycles = 0;
    uint32_t jalr_dependency_stall_cycles = 0;
    uint32_t csr_slow_cycles = 0; ///< mstatus, mepc, mtvec, mcause, mcycle, minstret, ...
    uint32_t csr_fast_cycles = 0; ///< every other CSR
    uint32_t fence_i_cycles = 0;
    uint32_t system_cycles = 0; ///< ecall, ebreak, mret, wfi, fence
    /// Added when control goes to a 32-bit instruction that is not word aligned (prefetch needs two fetches).
    uint32_t unaligned_target_cycles = 0;
    uint32_t mac_cycles = 0;          ///< p.mac/p.msu/p.macsN/p.mulsN
    uint32_t simd_cycles = 0;         ///< pv.* (SIMD, dot products)
    uint32_t hwloop_setup_cycles = 0; ///< lp.starti/endi/count/counti/setup/setupi
    uint32_t elw_extra_cycles = 0;    ///< p.elw costs a load plus this (L + 2 in total)

    bool operator==(const CoreTimingParams&) const = default;
};

} // namespace gap8
