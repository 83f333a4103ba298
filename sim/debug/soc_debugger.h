#pragma once
// GDB on the simulated GAP8: every core is a thread (1 the FC, 2..9 cluster cores 0..7), breakpoints and
// watchpoints, and what continue and step mean for the whole SoC. A stop happens on the simulation thread,
// inside the core that is about to execute (CoreDebug::before_insn), which serves the client there until it
// resumes: nothing in the scheduler's rounds changes, so a run with GDB is cycle for cycle the run without.
// Continue: every core runs as it would. Step: the same, until the selected core has retired one instruction
// (the other cores advance meanwhile, each on its own clock). Watchpoints: the watched RAM leaves the buses'
// fast path while set; a hit stops the SoC before the next instruction any core executes, naming the core
// that made the access (its pc is after the access).
#include <cstdint>
#include <deque>
#include <iosfwd>
#include <string>
#include <vector>

#include "platform/gap8/soc.h"
#include "sim/core/ri5cy_core.h"
#include "sim/debug/debug_target.h"
#include "sim/debug/gdb_protocol.h"
#include "sim/debug/gdb_server.h"
#include "sim/mem/bus.h"
#include "sim/mem/ram.h"

namespace gap8::debug {

class SocDebugger : public DebugTarget, private CoreDebug, private AccessWatcher {
  public:
    /// Hooks into every core of `soc`; `server` listens already. `log` (may be nullptr) hears of clients.
    SocDebugger(Gap8Soc& soc, GdbServer& server, std::ostream* log);
    ~SocDebugger() override;
    SocDebugger(const SocDebugger&) = delete;
    SocDebugger& operator=(const SocDebugger&) = delete;

    /// Before the first instruction: waits for a client and serves it until it resumes.
    void start();
    /// After the run: a fault stops once more for the client (its registers and memory as it left them);
    /// then the exit reply (W or X, README) and the client is let go.
    void finish(const RunResult& result);
    /// The client killed the program (`k`): the run ended as interrupted.
    bool killed() const { return killed_; }

    int thread_count() const override { return static_cast<int>(cores_.size()); }
    std::string thread_info(int thread) const override;
    std::optional<uint32_t> read_register(int thread, uint32_t regno) override;
    bool write_register(int thread, uint32_t regno, uint32_t value) override;
    size_t read_memory(int thread, uint32_t addr, uint8_t* out, size_t length) override;
    bool write_memory(int thread, uint32_t addr, const uint8_t* data, size_t length) override;
    bool insert_point(PointKind kind, uint32_t addr, uint32_t length, int thread) override;
    bool remove_point(PointKind kind, uint32_t addr, uint32_t length) override;
    std::string cannot_step(int thread) const override;

  private:
    struct Watch {
        PointKind kind;
        uint32_t addr, length;
        const Ram* ram;
        uint32_t offset; ///< of addr in ram
    };
    bool before_insn(Ri5cyCore& core, uint32_t pc) override;
    void on_access(const Bus& bus, const Ram& ram, uint32_t offset, uint32_t size, bool is_write) override;
    /// Serves the client until it resumes; `caller` is the thread about to execute (0: none). True if the
    /// caller must fetch its instruction again (its pc or memory changed, or the program is killed).
    bool serve(const StopInfo& stop, int caller);
    /// Takes the events that came while the SoC ran: a new client, Ctrl-C, a client gone, early packets.
    void take_events();
    void client_gone();
    void update_watchers();
    bool breakpoint_at(uint32_t pc) const;
    int thread_of(const Ri5cyCore& core) const;
    std::string state_of(int thread) const;

    Gap8Soc& soc_;
    GdbServer& server_;
    std::ostream* log_;
    GdbProtocol protocol_;
    std::vector<Ri5cyCore*> cores_;
    std::vector<uint32_t> breaks_sw_, breaks_hw_;
    std::vector<Watch> watches_;
    std::deque<std::string> early_packets_; ///< packets that came while the SoC ran, served at the next stop
    bool connected_ = false;
    bool awaiting_stop_ = false; ///< the client resumed and waits for a stop reply
    bool attach_pending_ = false, interrupt_pending_ = false;
    std::optional<StopInfo> watch_hit_;
    int step_thread_ = 0;     ///< the thread a step waits for (0: none)
    bool step_begun_ = false; ///< it has begun the instruction it steps
    int focus_thread_ = 0;    ///< only this thread may stop (0: any; Resume::focus_thread)
    int skip_thread_ = 0;     ///< this thread's next instruction, at skip_pc_, ignores its breakpoint
    uint32_t skip_pc_ = 0;
    bool memory_written_ = false;
    bool killed_ = false;
};

/// The signal GDB is told of for a fault (SIGILL, SIGBUS, SIGSEGV, SIGTRAP).
int fault_signal(const Fault& fault);

} // namespace gap8::debug
