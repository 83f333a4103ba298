#pragma once
// Running a sweep's points into DIR: each point is `gap8sim run DIR/points/NNNN.yaml --json` in a child
// process of its own (a crash or a hang of one point cannot take the others or the sweep down, and the
// single-threaded simulator runs as it is), at most `jobs` at once. Each finished point appends one whole
// line to DIR/results.jsonl and DIR/results.csv; at the end (or after a stop) both are rewritten sorted by
// point. A point whose configuration hash already has an "ok" row in DIR is not run again.
#include <csignal>
#include <cstdio>
#include <string>

#include "sim/sweep/shard.h"
#include "sim/sweep/sweep_file.h"

namespace gap8::sweep {

struct RunnerOptions {
    std::string executable; ///< the gap8sim that runs the points (the sweep's own)
    std::string out_dir;
    int jobs = 1;
    Shard shard;                 ///< 1/1: every point
    bool sharded = false;        ///< --shard given (recorded in DIR/sweep.json)
    std::string version, commit; ///< the sweep's gap8sim
    /// Set (by a signal handler) to stop: no point is started any more, the running ones are ended
    /// (SIGTERM) and not recorded, the results files are made whole.
    const volatile std::sig_atomic_t* stop = nullptr;
    std::FILE* progress = nullptr; ///< where progress goes (stderr); null: nowhere
    bool progress_bar = false;     ///< a terminal: one bar redrawn in place with an ETA; else a line a point
};

struct RunnerSummary {
    size_t points = 0;   ///< in the sweep
    size_t selected = 0; ///< in this shard
    size_t skipped = 0;  ///< done already (an "ok" row with the same configuration hash)
    size_t ran = 0;      ///< run now, recorded
    size_t failed = 0;   ///< of the selected, with a "failed" row at the end
    bool interrupted = false;
    double wall_s = 0, child_cpu_s = 0;
};

/// Runs `s` into `o.out_dir` (created if need be). Throws config::ConfigError for a sweep that does not
/// expand or resolve, and when DIR holds another sweep's results, another shard's or another commit's.
RunnerSummary run_sweep(const SweepFile& s, const RunnerOptions& o);

} // namespace gap8::sweep
