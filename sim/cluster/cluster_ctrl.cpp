#include "sim/cluster/cluster_ctrl.h"

#include <fmt/format.h>
#include <gap8/regs.h>

namespace gap8 {

namespace {
// Cluster cores boot here until the FC writes BOOTADDR ([ARCHI] reset value; the FC always sets it).
constexpr uint32_t kResetBootAddr = 0x1C000080;
} // namespace

ClusterCtrl::ClusterCtrl(const ClockDomain& domain, uint32_t cores, StartCore start)
    : domain_(domain), start_(std::move(start)), boot_addr_(cores, kResetBootAddr) {}

bool ClusterCtrl::access(MemRequest& r) {
    if (r.size != 4 || (r.offset & 3)) return false;
    uint32_t* reg = nullptr;
    switch (r.offset) {
    case GAP8_CLUSTER_CTRL_EOC_OFFSET: reg = &eoc_; break;
    case GAP8_CLUSTER_CTRL_EVENT_OFFSET: reg = &event_; break;
    case GAP8_CLUSTER_CTRL_CLUSTER_CFG_OFFSET: reg = &cfg_; break;
    case GAP8_CLUSTER_CTRL_CLK_GATE_OFFSET: reg = &clk_gate_; break;
    case GAP8_CLUSTER_CTRL_DBG_HALT_MASK_OFFSET: reg = &dbg_halt_mask_; break;
    case GAP8_CLUSTER_CTRL_DBG_STATUS_OFFSET:
        if (r.is_write) return false;
        r.data = 0; // no core is halted by the debug unit
        return true;
    case GAP8_CLUSTER_CTRL_FETCH_EN_OFFSET:
        if (!r.is_write) {
            r.data = fetch_en_;
            return true;
        }
        {
            const uint32_t mask = (uint32_t{1} << boot_addr_.size()) - 1;
            const uint32_t rising = r.data & ~fetch_en_ & mask;
            fetch_en_ = r.data & mask;
            const uint64_t cycle = domain_.cycle_at(r.time_ps);
            for (uint32_t core = 0; core < boot_addr_.size(); ++core)
                if (rising & (1u << core)) start_(core, boot_addr_[core], cycle);
            r.yield = true; // the scheduler must see the new cores before the writer goes on
        }
        return true;
    default:
        if (r.offset >= GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(0) &&
            r.offset < GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(boot_addr_.size())) {
            reg = &boot_addr_[(r.offset - GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(0)) / 4];
            break;
        }
        if (r.offset >= GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(0) &&
            r.offset < GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(kMaxCores)) {
            refusal_ =
                fmt::format("is BOOTADDR of cluster core {}, and the cluster has {} cores (cluster.cores): "
                            "no such core",
                            (r.offset - GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(0)) / 4, boot_addr_.size());
            r.refusal = refusal_.c_str();
        }
        return false;
    }
    if (r.is_write)
        *reg = r.data;
    else
        r.data = *reg;
    return true;
}

} // namespace gap8
