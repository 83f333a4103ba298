#pragma once
// --gdb [HOST:]PORT of `exec` and `run`: a GDB server (sim/debug/) that listens from the start of the
// command, hooks into the SoC before its first instruction and waits there for a client.
#include <iosfwd>
#include <memory>
#include <string>

#include "platform/gap8/soc.h"

namespace gap8::debug {
class GdbServer;
} // namespace gap8::debug

namespace gap8::session {

class GdbSession {
  public:
    /// Listens on "[HOST:]PORT" (127.0.0.1 unless a host is named); std::invalid_argument for a malformed
    /// address, std::runtime_error for one it cannot listen on. `log` hears of clients (may be nullptr).
    GdbSession(const std::string& address, std::ostream* log);
    ~GdbSession();
    GdbSession(const GdbSession&) = delete;
    GdbSession& operator=(const GdbSession&) = delete;

    /// Hooks GDB into every core of `soc`, then waits for a client and serves it until it resumes. Debugging
    /// ends when what it returns is destroyed (after the run, the SoC still there): the client hears how the
    /// run ended (a fault stops once more first).
    std::shared_ptr<void> attach(Gap8Soc& soc);
    /// The client killed the program (`k`): the run ended as interrupted.
    bool killed() const { return *killed_; }
    /// Where it listens ("127.0.0.1:1234").
    std::string address() const;

  private:
    std::unique_ptr<debug::GdbServer> server_;
    std::ostream* log_;
    std::shared_ptr<bool> killed_ = std::make_shared<bool>(false);
};

} // namespace gap8::session
