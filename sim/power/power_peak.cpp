#include "sim/power/power_peak.h"

#include <algorithm>

#include "sim/power/power_model.h"

namespace gap8::power {

namespace {

/// The costliest cycle of a core: its costliest instruction and its running clock tree.
double core_cycle_pJ(const CorePowerParams& c) {
    const double insn = *std::max_element(c.insn_pJ.begin(), c.insn_pJ.end());
    return insn + std::max({c.running_pJ_per_cycle, c.stalled_pJ_per_cycle, c.gated_pJ_per_cycle});
}

} // namespace

PeakPower peak_power_bound(const PowerParams& p, const PeakPoint& pt) {
    const double vref = p.reference_vdd_v;
    const double fc_dyn = p.dynamic_scale * (pt.fc_vdd_v / vref) * (pt.fc_vdd_v / vref);
    const double cl_dyn = p.dynamic_scale * (pt.cl_vdd_v / vref) * (pt.cl_vdd_v / vref);
    const SocPowerParams& s = p.soc;
    const double fc_pJ = core_cycle_pJ(s.fc_core) + 2 * std::max(s.fc_tcdm_read_pJ, s.fc_tcdm_write_pJ) +
                         4 * std::max(s.l2_read_pJ, s.l2_write_pJ) + s.fc_icache_refill_pJ +
                         4 * s.udma_byte_pJ + s.background_pJ_per_cycle;
    const ClusterPowerParams& c = p.cluster;
    const double cl_pJ = pt.cluster_cores * (core_cycle_pJ(c.core) + c.event_unit_wakeup_pJ) +
                         pt.tcdm_banks * std::max(c.tcdm_read_pJ, c.tcdm_write_pJ) + c.icache_refill_pJ +
                         8 * c.dma_byte_pJ + c.background_pJ_per_cycle;
    const double fc_leak_W = leakage_at(s.leakage_uW() * 1e-6, pt.fc_vdd_v, vref, p.leakage_volts_per_decade);
    const double cl_leak_W = leakage_at(c.leakage_uW(pt.cluster_cores, pt.tcdm_banks) * 1e-6, pt.cl_vdd_v,
                                        vref, p.leakage_volts_per_decade);
    return {.fc_W = fc_pJ * 1e-12 * fc_dyn * pt.fc_mhz * 1e6 + fc_leak_W,
            .cl_W = cl_pJ * 1e-12 * cl_dyn * pt.cl_mhz * 1e6 + cl_leak_W};
}

} // namespace gap8::power
