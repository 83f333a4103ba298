#pragma once
// How a simulation ended, as the name the reports give it (JSON "end", the text's "ended:").
#include "platform/gap8/soc.h"

namespace gap8::session {

/// "exited", "fault", "max_cycles", "deadlock", "paused", "breakpoint", "interrupted".
constexpr const char* end_name(RunResult::End e) {
    switch (e) {
    case RunResult::End::Exited: return "exited";
    case RunResult::End::Fault: return "fault";
    case RunResult::End::Limit: return "max_cycles";
    case RunResult::End::Deadlock: return "deadlock";
    case RunResult::End::Paused: return "paused";
    case RunResult::End::Breakpoint: return "breakpoint";
    case RunResult::End::Interrupted: return "interrupted";
    }
    return "?";
}

} // namespace gap8::session
