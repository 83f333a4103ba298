#include "sim/session/gdb_session.h"

#include "sim/debug/gdb_server.h"
#include "sim/debug/soc_debugger.h"

namespace gap8::session {

namespace {

/// Alive while the SoC runs under GDB; at its end the client hears how the run ended.
struct Attached {
    Attached(Gap8Soc& s, std::unique_ptr<debug::SocDebugger> d, std::shared_ptr<bool> k)
        : soc(s), debugger(std::move(d)), killed(std::move(k)) {}
    Attached(const Attached&) = delete;
    Attached& operator=(const Attached&) = delete;
    Gap8Soc& soc;
    std::unique_ptr<debug::SocDebugger> debugger;
    std::shared_ptr<bool> killed;
    ~Attached() {
        debugger->finish(soc.last_result());
        *killed = debugger->killed();
    }
};

} // namespace

GdbSession::GdbSession(const std::string& address, std::ostream* log)
    : server_(std::make_unique<debug::GdbServer>(debug::parse_listen_address(address))), log_(log) {}

GdbSession::~GdbSession() = default;

std::string GdbSession::address() const { return server_->address(); }

std::shared_ptr<void> GdbSession::attach(Gap8Soc& soc) {
    auto a =
        std::make_shared<Attached>(soc, std::make_unique<debug::SocDebugger>(soc, *server_, log_), killed_);
    a->debugger->start();
    *killed_ = a->debugger->killed();
    return a;
}

} // namespace gap8::session
