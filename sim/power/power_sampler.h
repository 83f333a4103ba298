#pragma once
// The power sampler: a scheduler time hook at every sample boundary (k x period) that reads the model's
// counters once there and keeps the energy of each domain in the window that just ended. No callback
// per event: the cost is one registry read per sample. The windows' energies add up exactly to the
// energy between the first and the last snapshot (each window is the difference of two snapshots).
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "sim/engine/clocked.h"
#include "sim/power/power_model.h"

namespace gap8::power {

/// Thrown by the sampler when a window beyond its limit would close (set_max_windows()): the run stops
/// there with a clear error instead of exhausting the host's memory.
struct SampleLimitReached : std::runtime_error {
    SampleLimitReached(uint64_t limit, TimePs period_ps);
    uint64_t limit;
};

class PowerSampler : public TimeHook {
  public:
    /// Starts at time 0 (before the run), windows of `period_ps`.
    PowerSampler(const PowerModel& model, TimePs period_ps);

    TimePs next_time() const override { return next_; }
    /// Closes every window whose end has come: the snapshot is settled to the window's end.
    void fire(TimePs now) override;
    /// Closes the last window at `end_ps` (the run's end); it may be shorter than a period. Later
    /// calls do nothing.
    void finish(TimePs end_ps);

    TimePs period_ps() const { return period_; }
    /// End of the last window closed so far: the run's end after finish() (the last window may be short).
    TimePs end_ps() const { return last_.time_ps; }
    /// At most `windows` windows (0: no limit); one more throws SampleLimitReached from fire()/finish().
    void set_max_windows(uint64_t windows) { max_windows_ = windows; }
    /// Energy of each window, per domain.
    const std::vector<double>& fc_J() const { return fc_J_; }
    const std::vector<double>& cl_J() const { return cl_J_; }

  private:
    void close(TimePs at);

    const PowerModel& model_;
    TimePs period_;
    TimePs next_;
    bool finished_ = false;
    uint64_t max_windows_ = 0;
    PowerSnapshot last_;
    std::vector<double> fc_J_, cl_J_;
};

} // namespace gap8::power
