#pragma once
// The cluster control unit (cluster_ctrl v2, gap8.md A4): boot addresses and fetch enable,
// which start the cluster cores, plus registers that are kept but change nothing in the
// model (EOC, EVENT, CLUSTER_CFG, CLUSTER_CLK_GATE, debug).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/engine/clock_domain.h"
#include "sim/mem/device.h"

namespace gap8 {

class ClusterCtrl : public Device {
  public:
    /// BOOTADDR registers the unit decodes: one per core of the largest GAP8 cluster. Those of cores the
    /// configured cluster does not have (index >= cluster.cores) are refused with that reason.
    static constexpr uint32_t kMaxCores = 8;

    /// Starts core `core` at `pc` from cycle `cycle` of the cluster domain.
    using StartCore = std::function<void(uint32_t core, uint32_t pc, uint64_t cycle)>;

    ClusterCtrl(const ClockDomain& domain, uint32_t cores, StartCore start);

    std::string_view name() const override { return "cluster_ctrl"; }
    bool access(MemRequest& request) override;

    uint32_t fetch_enable() const { return fetch_en_; }
    bool clock_gating() const { return clk_gate_ != 0; }

  private:
    const ClockDomain& domain_;
    StartCore start_;
    std::vector<uint32_t> boot_addr_;
    uint32_t fetch_en_ = 0;
    uint32_t eoc_ = 0, event_ = 0, cfg_ = 0, clk_gate_ = 0, dbg_halt_mask_ = 0;
    std::string refusal_; ///< why the last refused access was refused (MemRequest::refusal points here)
};

} // namespace gap8
