#pragma once
// A memory-mapped device (peripheral). Off the hot path: reached through the
// bus's slow path, so a virtual call per access is fine here.
#include <string_view>

#include "sim/mem/mem_request.h"

namespace gap8 {

class Device {
  public:
    virtual ~Device() = default;
    virtual std::string_view name() const = 0;
    /// Serves a read or a write; returns false for an access the device does not
    /// support (the initiator then takes an access fault).
    virtual bool access(MemRequest& request) = 0;
};

} // namespace gap8
