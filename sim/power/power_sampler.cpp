#include "sim/power/power_sampler.h"

#include <fmt/format.h>

namespace gap8::power {

PowerSampler::PowerSampler(const PowerModel& model, TimePs period_ps)
    : model_(model), period_(period_ps), next_(period_ps), last_(model.snapshot(0)) {}

SampleLimitReached::SampleLimitReached(uint64_t limit, TimePs period_ps)
    : std::runtime_error(fmt::format("the power trace reached {} samples ({:.3g} s simulated), the most this "
                                     "host's memory holds for the run: lower --sample-rate or --frames, or "
                                     "raise the clocks (traces/README.md, \"How large a trace gets\")",
                                     limit, double(limit) * double(period_ps) * 1e-12)),
      limit(limit) {}

void PowerSampler::close(TimePs at) {
    if (max_windows_ && fc_J_.size() >= max_windows_) throw SampleLimitReached(max_windows_, period_);
    PowerSnapshot now = model_.snapshot(at);
    const DomainEnergy e = model_.energy(last_, now);
    fc_J_.push_back(e.fc_J);
    cl_J_.push_back(e.cl_J);
    last_ = std::move(now);
}

void PowerSampler::fire(TimePs now) {
    while (!finished_ && next_ <= now) {
        close(next_);
        next_ += period_;
    }
}

void PowerSampler::finish(TimePs end_ps) {
    if (finished_) return;
    fire(end_ps);
    if (end_ps > last_.time_ps) close(end_ps);
    finished_ = true;
    next_ = kTimeNever;
}

} // namespace gap8::power
