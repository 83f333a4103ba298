#pragma once
// `exec`: a RISC-V ELF on the simulated GAP8 as a caller asks for it (the program, the platform, the
// outputs it wants), and what came of it: how the run ended, exec's summary, where the FC stopped.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "platform/gap8/params.h"
#include "platform/gap8/soc.h"
#include "sim/core/code_regions.h"
#include "sim/profile/profile_report.h"
#include "sim/session/observers.h"

namespace gap8::session {

struct ExecRequest {
    std::string program;        ///< the ELF's path
    Gap8Params platform;        ///< the resolved configuration
    uint64_t max_fc_cycles = 0; ///< 0: no limit
    /// The program's output (every core's), echoed as it runs; nullptr: only in the summary's "stdout".
    std::ostream* program_output = nullptr;
    /// Set: an instruction trace of every core (the FC's, then the cluster's) to this file; "": to stderr.
    std::optional<std::string> insn_trace;
    std::string signature;               ///< set: the signature's words to this file after the run
    std::vector<CodeRegionSpec> regions; ///< count every core's cycles by code region (a CodeRegionError
                                         ///< names a spec the ELF's symbols refuse)
    ObserverRequest observers;           ///< the profile and the timelines (observers.h)
};

/// What a progress report sees: FC cycles so far, instructions of every core, whether the FC sleeps.
struct ExecProgress {
    uint64_t fc_cycles = 0;
    uint64_t instructions = 0;
    bool fc_asleep = false;
};
using ExecProgressFn = std::function<void(const ExecProgress&)>;
/// Called with the SoC once it is loaded, before it runs; what it returns lives until the run ends (the
/// command line's interrupt handling).
using ExecBeforeRun = std::function<std::shared_ptr<void>(Gap8Soc&)>;

struct ExecResult {
    RunResult run;                          ///< how the simulation ended
    nlohmann::ordered_json report;          ///< exec's summary (run_report.h), without the process status
    std::string fault_text;                 ///< a fault's message (fault_message), else empty
    std::string fc_at;                      ///< where the FC stopped: "pc 0x1c008080 (main+0x10)"
    std::vector<std::string> output_errors; ///< "cannot write the signature: ..." (the run itself ran)
    std::vector<profile::TopFunction> top_functions; ///< with --profile: the 10 of most cycles, all cores
    uint64_t late_vcd_changes = 0;                   ///< with --vcd: 0 expected (observers.h)
};

/// Reads the ELF, builds and loads the SoC, opens every output before the run (as FILE.partial: an
/// unwritable path fails before anything runs, and a run that ends early leaves each file whole or
/// absent), runs, then commits the outputs (no signature after an interrupted run). Errors before the run
/// are exceptions (loader::ElfError, LoadError, CodeRegionError, trace::TraceError, std::runtime_error).
ExecResult exec_program(const ExecRequest& request, const ExecProgressFn& progress = {},
                        const ExecBeforeRun& before_run = {});

} // namespace gap8::session
