#pragma once
// A memory-mapped device (peripheral). Off the hot path: reached through the
// bus's slow path, so a virtual call per access is fine here.
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/mem/mem_request.h"

namespace gap8 {

/// A request that a device cannot carry out and that the program should hear about in
/// words (e.g. a DMA command with an address outside L2): a guest fault, not a RISC-V trap.
/// The core that made the request stops on it (no trap handler runs), and the run ends as
/// on an unhandled trap, with the core, its pc, `kind` and this message.
class DeviceError : public std::runtime_error {
  public:
    /// `kind` names what refused ("dma"); `what` says what was wrong.
    DeviceError(std::string kind, const std::string& what)
        : std::runtime_error(what), kind_(std::move(kind)) {}
    const std::string& kind() const { return kind_; }

  private:
    std::string kind_;
};

class Device {
  public:
    virtual ~Device() = default;
    virtual std::string_view name() const = 0;
    /// Serves a read or a write; returns false for an access the device does not
    /// support (the initiator then takes an access fault).
    virtual bool access(MemRequest& request) = 0;
};

} // namespace gap8
