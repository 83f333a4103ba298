#pragma once
// The test-and-set alias of the cluster L1 (gap8.md A2): a load through it returns the
// word and writes -1 in the same bank access, so one instruction takes a lock; a store
// through it is an ordinary store. It books the bank like any other L1 access.
#include "sim/engine/clock_domain.h"
#include "sim/mem/device.h"
#include "sim/mem/tcdm.h"

namespace gap8 {

class TasAlias : public Device {
  public:
    TasAlias(Tcdm& tcdm, const ClockDomain& domain) : tcdm_(tcdm), domain_(domain) {}
    std::string_view name() const override { return "l1_tas"; }
    bool access(MemRequest& request) override;

  private:
    Tcdm& tcdm_;
    const ClockDomain& domain_;
};

} // namespace gap8
