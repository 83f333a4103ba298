#pragma once
// Builds a GAP8 from its parameters: the FC/SoC clock domain, the memories (L3 behind the uDMA), the APB
// peripherals and the uDMA, the fabric controller and its event unit, and the cluster in its own
// clock domain, and wires them to the scheduler (sim/engine/scheduler.h), which runs them.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "platform/gap8/load_image.h"
#include "platform/gap8/params.h"
#include "sim/cluster/cluster.h"
#include "sim/core/code_regions.h"
#include "sim/core/core_agent.h"
#include "sim/core/ri5cy_core.h"
#include "sim/engine/activity_registry.h"
#include "sim/engine/clock_domain.h"
#include "sim/engine/engine.h"
#include "sim/engine/periodic_hook.h"
#include "sim/engine/run_control.h"
#include "sim/engine/scheduler.h"
#include "sim/loader/elf.h"
#include "sim/mem/bus.h"
#include "sim/mem/core_waker.h"
#include "sim/mem/icache.h"
#include "sim/mem/ram.h"
#include "sim/periph/event_unit.h"
#include "sim/periph/fc_timer.h"
#include "sim/periph/gpio.h"
#include "sim/periph/soc_ctrl.h"
#include "sim/periph/stdout_device.h"
#include "sim/udma/l3_memory.h"
#include "sim/udma/udma.h"

namespace gap8 {

/// How a run ended.
struct RunResult {
    using End = StopReason;
    End end = End::Exited;
    int32_t exit_code = 0;
    std::string exit_how; ///< "soc_ctrl CORESTATUS" or "tohost"
    std::optional<Fault> fault;
    std::string fault_core; ///< "fc" or "cl3": the core that stopped on the fault
    uint64_t fc_cycles = 0;
    TimePs time_ps = 0;
};

class Gap8Soc : private CoreWaker {
  public:
    /// `stdout_echo` receives the program's output line by line (nullptr: only kept).
    Gap8Soc(const Gap8Params& params, std::ostream* stdout_echo);

    /// Checks every segment and `tohost` against the FC's memory map, then loads them all (or
    /// none; LoadError), arms `tohost` if the program has one and points the FC at the entry.
    void load(const loader::ElfImage& image);

    /// Called about every `progress_cycles` FC cycles (or the same time while the FC
    /// sleeps) with the FC cycles done so far.
    using Progress = std::function<void(uint64_t fc_cycles)>;
    /// Runs until the program ends, a core faults, every core sleeps with nothing pending
    /// (a deadlock), the FC's clock has run `max_fc_cycles`, or a pause; can be called again to
    /// resume. The progress period is fixed by the first call (default 2^24 FC cycles): the
    /// period cuts the FC's runs, so it is part of what makes every run the same.
    RunResult run(uint64_t max_fc_cycles, const Progress& progress = {}, uint64_t progress_cycles = 0);
    /// What the last run() returned (a debugger tells its client how the run ended).
    const RunResult& last_result() const { return last_result_; }

    const Gap8Params& params() const { return params_; }
    Scheduler& scheduler() { return scheduler_; }
    /// Every component's counters (paths in traces/README.md); computed ones read at a time.
    const ActivityRegistry& activity() const { return activity_; }
    ClockDomain& fc_domain() { return fc_domain_; }
    Ri5cyCore& fc() { return *fc_; }
    bool fc_sleeping() const { return fc_agent_->sleeping(); }
    /// What the registry's counters of the FC read (its state, cycles and sleep at a time).
    const CoreProbe& fc_probe() const { return fc_agent_->probe(); }
    Bus& fc_bus() { return *fc_bus_; }
    Cluster& cluster() { return *cluster_; }
    EventUnit& fc_event_unit() { return *fc_eu_; }
    StdoutDevice& stdout_device() { return stdout_; }
    Gpio& gpio() { return gpio_; }
    /// The uDMA (its HyperBus channel) and the HyperRAM behind it: fill L3 before boot.
    Udma& udma() { return *udma_; }
    L3Memory& l3() { return udma_->l3(); }
    /// Attributes the cycles of the FC and of every cluster core to `table`'s code regions from now on
    /// (call it before run()), and registers `fc/region/<name>` and `cluster/core<i>/region/<name>`
    /// (traces/README.md). Once per SoC: std::logic_error on a second call.
    void set_code_regions(std::shared_ptr<const CodeRegions> table);

  private:
    void wake(uint32_t core, uint64_t cycle, uint32_t value) override;
    void map_cluster_for_fc();

    Gap8Params params_;
    RunControl run_;
    Scheduler scheduler_;
    ClockDomain fc_domain_;
    Ram rom_, fc_tcdm_, l2_;
    StdoutDevice stdout_;
    SocCtrl soc_ctrl_;
    Gpio gpio_;
    FcTimer fc_timer_;
    Icache fc_icache_;
    std::unique_ptr<EventUnit> fc_eu_;
    std::unique_ptr<Udma> udma_;
    std::unique_ptr<Bus> fc_bus_;
    std::unique_ptr<Ri5cyCore> fc_;
    std::unique_ptr<Cluster> cluster_;
    std::unique_ptr<CoreAgent> fc_agent_;
    ActivityRegistry activity_;
    std::shared_ptr<const CodeRegions> code_regions_;
    std::vector<CodeRegionProbe> fc_region_probes_;
    Progress progress_;
    PeriodicHook progress_hook_;
    RunResult last_result_;
};

} // namespace gap8
