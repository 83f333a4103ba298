#pragma once
// The timelines of a run (`--vcd`, `--timeline`): the VCD for GTKWave and the Trace Event JSON for Perfetto,
// fed by every core's tracer (state, pc, calls), the cluster DMA's, the event unit's, the uDMA's and the
// GPIO's observers (exact edges), and a time hook that samples the activity registry every period (the
// power of each domain, TCDM bank conflicts) and writes the VCD up to the time every source has reached.
// The signals and tracks are listed in sim/timeline/README.md.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "platform/gap8/soc.h"
#include "sim/engine/clocked.h"
#include "sim/loader/elf.h"
#include "sim/power/power_model.h"
#include "sim/profile/function_table.h"
#include "sim/timeline/core_timeline.h"
#include "sim/timeline/trace_event_writer.h"
#include "sim/timeline/vcd_writer.h"

namespace gap8::timeline {

/// The groups of VCD signals `--vcd-signals` chooses from.
enum VcdGroup : uint32_t {
    kState = 1,     ///< each core's state and stall cause
    kPc = 2,        ///< each core's pc
    kDma = 4,       ///< each DMA channel's busy and bytes
    kTcdm = 8,      ///< TCDM bank conflicts
    kBarriers = 16, ///< event-unit barriers
    kMarkers = 32,  ///< the GPIO pads, the layer and the frame
    kPower = 64,    ///< the power of each domain
    kAllGroups = 127,
};
/// "state,pc,dma" -> the mask; "all" is every group. std::invalid_argument naming an unknown group and the
/// known ones.
uint32_t parse_vcd_groups(std::string_view list);
/// The names of the groups, in order, for --help and the error.
std::string vcd_group_names();

struct TimelineOptions {
    std::FILE* vcd = nullptr; ///< not owned; nullptr: no VCD
    uint32_t vcd_groups = kAllGroups;
    std::FILE* json = nullptr; ///< not owned; nullptr: no Trace Event file
    std::string version;       ///< "gap8sim 0.1.0 (commit ...)"
    TimePs sample_period_ps =
        10'000'000; ///< the power and the sampled counters (10 µs), and the VCD's flushes
    TimePs min_call_span_ps = 1'000'000; ///< shorter calls are not written as spans
};

class Timeline : public TimeHook {
  public:
    /// Declares every signal and track of `soc`'s components and writes the files' headers; `power` (may be
    /// nullptr: no power signals) must outlive it, as must `soc` and `image`.
    Timeline(Gap8Soc& soc, const loader::ElfImage& image, const power::PowerModel* power,
             const TimelineOptions& options);
    Timeline(const Timeline&) = delete;
    Timeline& operator=(const Timeline&) = delete;

    /// The tracer of each core, the FC's first (nullptr for every one when no signal needs the cores).
    std::vector<InsnTracer*> tracers();
    /// Attaches the DMA, event unit, uDMA and GPIO observers and the time hook.
    void attach();
    /// `run`: the layers' names, one inference's worth (the layer pad toggles layers + 1 times per frame).
    void set_layers(std::vector<std::string> names) { layer_names_ = std::move(names); }

    TimePs next_time() const override { return next_sample_; }
    void fire(TimePs now) override;
    /// Writes everything left and closes both files' structure (the run ended, however it ended, at `end`).
    void finish(TimePs end);
    /// VCD changes reported for a time already written (0 expected: the tests check it).
    uint64_t late_vcd_changes() const { return vcd_ ? vcd_->late_changes() : 0; }

  private:
    void declare_vcd(const TimelineOptions& o);
    void declare_tracks();
    void on_dma(bool end, uint32_t channel, uint64_t cycle, uint32_t bytes, bool to_l1);
    void on_gpio(TimePs t, uint32_t padout);
    void sample(TimePs now);

    Gap8Soc& soc_;
    const power::PowerModel* power_;
    profile::FunctionTable functions_;
    std::unique_ptr<VcdWriter> vcd_;
    std::unique_ptr<TraceEventWriter> json_;
    uint32_t groups_ = 0;
    TimePs period_ps_, min_span_ps_;
    TimePs next_sample_ = 0;
    std::vector<std::unique_ptr<CoreTimeline>> cores_;
    std::vector<CoreTimeline::VcdSignals> core_vcd_; ///< FC first, declared with the VCD's header
    bool cores_traced_ = false;

    // VCD signal ids.
    struct DmaChannel {
        uint32_t busy_id = 0, bytes_id = 0, tid = 0;
        uint32_t active = 0;
        uint64_t bytes = 0;
        std::vector<TimePs> starts; ///< of the transfers in progress, oldest first
        TimePs last_span_end = 0;
    };
    std::vector<DmaChannel> dma_;
    uint32_t conflicts_id_ = 0, barriers_id_ = 0, gpio_id_ = 0, layer_id_ = 0, frame_id_ = 0;
    uint32_t fc_power_id_ = 0, cl_power_id_ = 0;
    uint64_t barriers_ = 0;
    std::vector<CounterRef> bank_conflicts_;

    // Trace Event tracks.
    uint32_t l3_tid_ = 0, layers_tid_ = 0, frames_tid_ = 0;
    std::vector<std::string> layer_names_;
    uint32_t padout_ = 0;
    uint64_t layer_edges_ = 0;
    TimePs layer_start_ = 0, frame_start_ = 0;
    int frame_ = 0;

    std::optional<power::PowerSnapshot> last_power_;
    TimePs last_sample_ = 0;
};

} // namespace gap8::timeline
