#pragma once
// The APB SoC control block, reduced to what a run needs: CORESTATUS, whose
// write with bit 31 set is the end of computation carrying the exit code.
#include "sim/engine/run_control.h"
#include "sim/mem/device.h"

namespace gap8 {

class SocCtrl : public Device {
  public:
    explicit SocCtrl(RunControl& run) : run_(run) {}
    std::string_view name() const override { return "soc_ctrl"; }
    bool access(MemRequest& request) override;

  private:
    RunControl& run_;
    uint32_t corestatus_ = 0;
};

} // namespace gap8
