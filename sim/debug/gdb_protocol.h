#pragma once
// The GDB remote serial protocol's commands, all-stop mode, over a DebugTarget: one packet in, one reply
// out (the empty reply for any packet it does not know), and what the target does next (resume, step,
// detach, kill). Every thread is a core. Stateless but for the selected threads and the last stop.
#include <cstdint>
#include <string>
#include <string_view>

#include "sim/debug/debug_target.h"

namespace gap8::debug {

/// Why the target stopped, as a stop reply says it.
struct StopInfo {
    enum class Reason : uint8_t { Attach, Breakpoint, HardwareBreakpoint, Step, Watch, Interrupt, Signal };
    Reason reason = Reason::Attach;
    int thread = 1;
    int signal = 5;                     ///< SIGTRAP; SIGINT (2) for an interrupt; a fault's signal
    PointKind watch = PointKind::Write; ///< Reason::Watch: which kind hit
    uint32_t watch_addr = 0;            ///< Reason::Watch: the address accessed
};

/// What the target does after a packet.
struct Resume {
    enum class Kind : uint8_t { None, Continue, Step, Detach, Kill };
    Kind kind = Kind::None;
    int step_thread = 0; ///< Kind::Step: the thread that retires one instruction (time advances for all)
    /// Set when GDB resumed this thread alone (`vCont;c:T`, `vCont;s:T`: stepping over a breakpoint, or a
    /// software single step): the other cores run as always (the SoC has one time), but only this thread's
    /// stops are reported, as GDB expects. 0: every thread's are (`vCont;c`, `vCont;s:T;c`).
    int focus_thread = 0;
};

class GdbProtocol {
  public:
    explicit GdbProtocol(DebugTarget& target) : target_(target) {}

    /// The reply to one packet's payload (escapes still in), "" for the empty reply; `resume` says what
    /// happens next (Kind::Kill: no reply is sent).
    std::string handle(std::string_view packet, Resume& resume);
    /// The stop reply for `stop` (`T05thread:3;swbreak:;`), which becomes the last stop (`?`); the
    /// selected threads become its thread, as GDB expects.
    std::string stop_reply(const StopInfo& stop);
    /// A new client: the threads selected are the last stop's again.
    void reset_selection();

  private:
    std::string query(std::string_view packet);
    std::string read_registers();
    std::string write_registers(std::string_view hex);
    std::string read_memory(std::string_view args);
    std::string write_memory(std::string_view args, bool binary);
    std::string point(std::string_view packet, bool insert);
    std::string select_thread(std::string_view packet);
    std::string v_packet(std::string_view packet, Resume& resume);
    std::string resume_with(std::string_view actions, Resume& resume);
    /// `thread` as GDB names it (-1 all, 0 any) to one of ours, or 0 if there is none.
    int thread_of(std::string_view id, bool allow_all) const;

    DebugTarget& target_;
    StopInfo last_stop_;
    int g_thread_ = 1; ///< Hg: registers and memory
    int c_thread_ = 1; ///< Hc: the legacy `s` and `c`
};

} // namespace gap8::debug
