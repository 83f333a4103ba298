#pragma once
// SIGINT and SIGTERM: a run stops at the next instruction boundary and reports; any other command removes
// the .partial files it was writing and exits 130. Either way no output file is left half-written.
#include "sim/engine/scheduler.h"
#include "sim/mem/core_clock.h"

namespace gap8::cli {

/// Installs the process-wide handlers (main() calls it once): a signal removes every open
/// trace::AtomicFile's .partial and ends the process with kExitInterrupted.
void install_interrupt_handlers();

/// From here to the end of the process SIGINT and SIGTERM are blocked (a signal that arrives is discarded
/// at exit): for the last step of a command whose work is done (publishing a file set, printing the report
/// that gives the status), so that the status printed is the status returned and the files are all there.
void defer_interrupts_to_exit();

/// While it lives, SIGINT/SIGTERM ask `scheduler` to stop (StopReason::Interrupted) instead: the run
/// ends at the end of its current round and the command reports it. A second signal ends the process
/// as install_interrupt_handlers() does.
class InterruptibleRun {
  public:
    /// `leader` is the clock of the core that runs alone for long stretches (the FC): it is cut at once.
    InterruptibleRun(Scheduler& scheduler, CoreClock& leader);
    ~InterruptibleRun();
    InterruptibleRun(const InterruptibleRun&) = delete;
    InterruptibleRun& operator=(const InterruptibleRun&) = delete;
    /// The signal that interrupted the run (SIGINT, SIGTERM), 0 if none did.
    static int signal_caught();
};

} // namespace gap8::cli
