#pragma once
// How a simulation ended, as the process status (exit_codes.h): one mapping for `gap8sim exec` and
// `gap8sim run` (the name of the end, JSON "end", is sim/session/run_end.h).
#include "platform/gap8/soc.h"
#include "sim/cli/exit_codes.h"

namespace gap8::cli {

/// The process status of a run: the program's exit code as program_exit_status() maps it, or the code of
/// the way the run stopped.
constexpr int exit_status(const RunResult& result) {
    switch (result.end) {
    case RunResult::End::Exited: return program_exit_status(result.exit_code);
    case RunResult::End::Fault: return kExitFault;
    case RunResult::End::Limit: return kExitMaxCycles;
    case RunResult::End::Deadlock: return kExitDeadlock;
    case RunResult::End::Interrupted: return kExitInterrupted;
    case RunResult::End::Paused: // neither command pauses nor sets breakpoints (a debugger will)
    case RunResult::End::Breakpoint: return kExitMaxCycles;
    }
    return kExitUsage;
}

} // namespace gap8::cli
