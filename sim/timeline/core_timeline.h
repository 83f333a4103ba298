#pragma once
// One core on the timelines (an InsnTracer, on the tracing loop): its state (off, running, stalled by
// cause, sleeping) and pc as VCD signals, and its calls as nested spans on its Trace Event track.
#include <cstdint>
#include <vector>

#include "sim/core/core_activity.h"
#include "sim/core/ri5cy_core.h"
#include "sim/profile/function_table.h"
#include "sim/profile/stall_causes.h"
#include "sim/timeline/trace_event_writer.h"
#include "sim/timeline/vcd_writer.h"

namespace gap8::timeline {

/// The values of a core's `state` signal.
enum class CoreState : uint8_t { Off = 0, Running = 1, Stalled = 2, Sleeping = 3 };

class CoreTimeline : public InsnTracer {
  public:
    struct VcdSignals {
        VcdWriter* vcd = nullptr; ///< nullptr: no VCD signals
        bool state = false, pc = false;
        uint32_t state_id = 0, stall_id = 0, pc_id = 0;
    };
    struct Track {
        TraceEventWriter* writer = nullptr; ///< nullptr: no spans
        uint32_t tid = 0;
        TimePs min_span_ps = 0; ///< shorter calls are not written
    };
    CoreTimeline(const CoreProbe& probe, const profile::FunctionTable& functions, VcdSignals vcd,
                 Track track);

    void on_insn(const Hart& hart, uint64_t start_cycle, uint32_t pc, const Decoded& insn) override;
    /// From a time hook at `now`: a core that sleeps since before `now` shows it from where it fell asleep.
    void sample(TimePs now);
    /// Closes the calls still open at `end` (the outermost last).
    void finish(TimePs end);

  private:
    TimePs time_of(uint64_t cycle) const { return probe_.domain->time_of_cycle(cycle); }
    void set_state(TimePs t, CoreState s, profile::Cause cause = profile::Cause::Running);

    struct Call {
        uint32_t function;
        TimePs start;
    };
    const CoreProbe& probe_;
    const profile::FunctionTable& functions_;
    VcdSignals vcd_;
    Track track_;
    bool started_ = false;
    uint64_t last_end_ = 0;
    profile::CauseCycles last_causes_{};
    CoreState state_ = CoreState::Off;
    std::vector<Call> calls_;
};

} // namespace gap8::timeline
