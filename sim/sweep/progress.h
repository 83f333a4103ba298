#pragma once
// A sweep's progress on stderr: on a terminal, one bar redrawn in place (points done of those to run,
// failures, elapsed time and an ETA from the mean time a point has taken so far); elsewhere (a log file, a
// Slurm job's output) one line per finished point.
#include <chrono>
#include <cstdio>

#include "sim/sweep/points.h"
#include "sim/sweep/results.h"

namespace gap8::sweep {

class Progress {
  public:
    /// `out` null: silent. `to_run`: the points this run starts.
    Progress(std::FILE* out, bool bar, size_t to_run);
    void point_done(const Point& p, const Row& row, double seconds);
    /// Redraws the bar (at most a few times a second).
    void tick();
    /// Ends the bar's line.
    void finish();

  private:
    void draw();
    std::FILE* out_;
    bool bar_;
    size_t to_run_, done_ = 0, failed_ = 0;
    std::chrono::steady_clock::time_point started_, drawn_;
    bool shown_ = false;
};

/// "1 m 05 s", "12 s": a duration for people.
std::string duration_text(double seconds);

} // namespace gap8::sweep
