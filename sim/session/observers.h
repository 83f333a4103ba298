#pragma once
// What a run is watched with besides its report, for `exec` and `run` alike: the profile (`--profile FILE`:
// the table and FILE.folded), the VCD (`--vcd FILE`, `--vcd-signals`) and the Trace Event timeline
// (`--timeline FILE`). Every file is opened before the run (an unwritable path fails before anything runs,
// trace::AtomicFile), the timelines are written as the run streams, and finish() writes what is left and
// puts each file in place, whole, however the run ended (an interrupt included, as the instruction trace).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "platform/gap8/soc.h"
#include "sim/loader/elf.h"
#include "sim/power/power_model.h"
#include "sim/profile/profile.h"
#include "sim/profile/profile_report.h"
#include "sim/timeline/timeline.h"
#include "sim/trace/atomic_file.h"
#include "sim/tracing/fanout_tracer.h"

namespace gap8::session {

struct ObserverRequest {
    std::string profile; ///< set: the profile table to this file, the folded stacks to FILE.folded
    std::string vcd;     ///< set: the VCD to this file
    uint32_t vcd_groups = timeline::kAllGroups;
    std::string timeline; ///< set: the Trace Event JSON to this file
    std::string version;  ///< the simulator's, for the files' headers

    bool any() const { return !profile.empty() || !vcd.empty() || !timeline.empty(); }
};

class RunObservers {
  public:
    /// Opens every requested file (trace::TraceError naming one that cannot be written).
    explicit RunObservers(ObserverRequest request);
    RunObservers(const RunObservers&) = delete;
    RunObservers& operator=(const RunObservers&) = delete;

    /// Watches `soc` running `image` (both must outlive this); `power` (may be nullptr) gives the timelines'
    /// power; `insn_traces` (FC first, may be empty) share the cores with the profile and the timelines.
    void attach(Gap8Soc& soc, const loader::ElfImage& image, const power::PowerModel* power,
                const std::vector<InsnTracer*>& insn_traces = {});
    /// `run`: the network's layers (their names, one inference) and the runner's code regions.
    void set_layers(const std::vector<std::string>& names, const std::vector<CodeRegionSpec>& regions);
    /// Writes what is left as of `end` and commits the files (the SoC must still exist); a failure is a
    /// trace::TraceError.
    void finish(TimePs end);
    /// finish(), with a failure kept in error() instead.
    void finish_noexcept(TimePs end) noexcept;
    /// "cannot write ...: why", or "" after a finish that wrote everything.
    const std::string& error() const { return error_; }

    const profile::Profile* profile() const { return profile_.get(); }
    /// VCD changes reported for a time already written (0 expected; the tests check it).
    uint64_t late_vcd_changes() const { return timeline_ ? timeline_->late_vcd_changes() : 0; }
    /// The power model the timelines read (owned here when the caller has none to give).
    std::unique_ptr<power::PowerModel> own_power;

  private:
    ObserverRequest request_;
    std::optional<trace::AtomicFile> profile_file_, folded_file_, vcd_file_, json_file_;
    std::unique_ptr<profile::Profile> profile_;
    std::unique_ptr<timeline::Timeline> timeline_;
    std::vector<std::unique_ptr<FanoutTracer>> fanouts_;
    uint32_t profile_pads_ = 0;
    std::string error_;
    bool finished_ = false;
};

} // namespace gap8::session
