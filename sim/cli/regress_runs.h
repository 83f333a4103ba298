#pragma once
// One run of a regression (`gap8sim regress record` and `check`): a run file run as `gap8sim run RUN.yaml`
// runs it, with a check's platform and power overrides over the file, and its per-layer metrics.
#include <cstddef>
#include <string>
#include <vector>

#include "sim/cli/config_options.h"
#include "sim/regress/baseline.h"
#include "sim/session/run_config.h"

namespace gap8::cli {

struct MeasuredRun {
    std::string network;                      ///< net.id: what ran
    std::vector<regress::LayerRecord> layers; ///< every frame's layers, every metric set
    std::string error;                        ///< set: the run failed (a fault, a deadlock, a check mismatch)
    bool interrupted = false;                 ///< SIGINT or SIGTERM stopped it
    double seconds = 0;                       ///< host time
};

/// Runs `choices` (a run file's, read by session::read_run_file) on the platform `gap8sim run` builds for
/// it with `overrides` (-p, --opp, --config, --fc-mhz, ...; -p power.KEY for the power model) over it; no
/// trace is written (the file's trace.dir is not used). A bad configuration or input throws, as `run`'s.
/// `label` names the run in the progress line shown on a terminal.
MeasuredRun measure_run(const session::RunChoices& choices, const ConfigOptions& overrides,
                        const std::string& label);

/// "1 layer", "2 layers".
std::string count_of(std::size_t n, const char* noun);
/// "regress: [2/5] dory-residual: 9 layers, 0.5 s" on stderr, after run i of n.
void progress_line(std::size_t i, std::size_t n, const std::string& name, const MeasuredRun& m);

} // namespace gap8::cli
