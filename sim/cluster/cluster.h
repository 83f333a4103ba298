#pragma once
// The GAP8 cluster: eight RI5CY cores in the cluster clock domain, their banked L1
// (TCDM), the shared instruction cache, the cluster control unit, the event unit and
// the DMA, and the scheduler that interleaves the cores.
//
// Scheduling: cores run back to back, each on its own cycle counter, and synchronise
// only at memory accesses. A core may start an instruction that reaches a device (the
// event unit, the DMA, the test-and-set alias, ...) only when no other running core is
// earlier (ties go round-robin, the priority rotating every cycle), so devices see
// requests in time order; an L1/L2 access may run up to cluster.sync_lookahead_cycles
// ahead (the TCDM books bank cycles exactly whatever the order, so conflicts still cost
// their cycles; within the look-ahead the first simulated request wins the bank). Engine
// events (DMA bursts, completions) run when every core has reached their time. Sleeping
// and idle cores cost nothing.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/cluster/cluster_ctrl.h"
#include "sim/cluster/cluster_params.h"
#include "sim/cluster/core_order.h"
#include "sim/cluster/register_file.h"
#include "sim/cluster/tas_alias.h"
#include "sim/core/code_regions.h"
#include "sim/core/core_activity.h"
#include "sim/core/ri5cy_core.h"
#include "sim/dma/mchan.h"
#include "sim/engine/activity_registry.h"
#include "sim/engine/clock_domain.h"
#include "sim/engine/clocked.h"
#include "sim/engine/engine.h"
#include "sim/engine/run_control.h"
#include "sim/engine/scheduler.h"
#include "sim/mem/bus.h"
#include "sim/mem/core_waker.h"
#include "sim/mem/ram.h"
#include "sim/mem/soc_bridge.h"
#include "sim/mem/tcdm.h"
#include "sim/periph/event_unit.h"

namespace gap8 {

/// SoC-side things the cluster cores reach through the cluster's SoC bridge, and where the SoC maps
/// them (base and size; the cost of reaching them is the bridge's, ClusterParams::soc_bridge, on the
/// SoC domain's clock).
struct ClusterSocView {
    const ClockDomain* soc_domain = nullptr; ///< the SoC (FC) clock, which L2 and the APB run on
    Ram* l2 = nullptr;
    RegionParams l2_window;
    Ram* fc_tcdm = nullptr;
    RegionParams fc_tcdm_window;
    Device* stdout_ = nullptr;
    RegionParams stdout_window;
    Device* soc_ctrl = nullptr;
    RegionParams soc_ctrl_window;
    Device* gpio = nullptr;
    RegionParams gpio_window;
    Device* fc_event_unit = nullptr; ///< the FC's event unit, global window: how the cluster wakes the FC
    RegionParams fc_event_unit_window;
};

class Cluster : public CoreWaker, public Clocked {
  public:
    using CoreState = CoreLife::State;

    /// The cluster clocked at `clock_mhz`, its cores reaching the SoC through `soc`, run by `scheduler`.
    Cluster(Scheduler& scheduler, const ClusterParams& params, double clock_mhz, RunControl& run,
            const ClusterSocView& soc);

    ClockDomain& domain() { return domain_; }
    const SocBridge& soc_bridge() const { return bridge_; }
    Ram& l1() { return l1_; }
    Tcdm& tcdm() { return tcdm_; }
    Icache& icache() { return icache_; }
    ClusterCtrl& ctrl() { return ctrl_; }
    EventUnit& event_unit() { return eu_; }
    Mchan& dma() { return dma_; }
    Device& icache_ctrl() { return icache_ctrl_; }
    uint32_t cores() const { return static_cast<uint32_t>(cores_.size()); }
    Ri5cyCore& core(uint32_t i) { return *cores_[i]; }
    CoreState state(uint32_t i) const { return life_[i].state; }
    /// Cycle at which core i was started (0 if never).
    uint64_t start_cycle(uint32_t i) const { return life_[i].start_cycle; }
    /// What the registry's counters of core i read (its state, cycles and sleep at a time).
    const CoreProbe& probe(uint32_t i) const { return probes_[i]; }
    /// Registers the cores (`cluster/core<i>/...`), their buses (`mem/<region>/cluster/core<i>/...`),
    /// the TCDM banks, the icache and the DMA. Call once the chip is wired.
    void register_activity(ActivityRegistry& registry);
    /// Gives every core the code-region table `table` (nullptr: none), every region at 0
    /// (sim/core/code_regions.h); the cluster keeps it alive.
    void set_code_regions(std::shared_ptr<const CodeRegions> table);
    /// Registers `cluster/core<i>/region/<name>` for the installed table's regions (after
    /// register_activity; once per registry).
    void register_code_region_activity(ActivityRegistry& registry);
    bool ever_started() const { return ever_started_; }
    /// Cluster cycles from the first core start (the FC powering the cluster up) to `at`; 0 before.
    uint64_t powered_cycles(TimePs at) const;

    // As the scheduler's agent: the cores, each on its own cycle counter, arbitrated as above.
    std::string_view name() const override { return "cluster"; }
    /// True if a core runs.
    bool running() const override { return !order_.empty(); }
    /// The earliest time of a running core (kTimeNever if none runs).
    TimePs time() const override;
    /// Runs the cores until all of them have reached `safe_ps`, the FC was woken (preempt), the run
    /// halted or a core faulted. Engine events are the scheduler's: it stops the cores at each.
    void run_to(TimePs safe_ps) override { run_cores(domain_.cycle_at(safe_ps)); }
    /// A limit set by another clock domain (the FC) is moved to the next epoch boundary, so that
    /// where the FC cuts the cluster's run does not change the order of the cores' accesses.
    TimePs stop_point(TimePs until) const override;
    bool faulted() const override { return faulted_.has_value(); }
    /// Sleeping cores sleep up to `t`, so that every core's cycles span the same cluster time.
    void settle(TimePs t) override;

    /// The core that stopped the run on an unhandled trap, if any.
    std::optional<uint32_t> faulted_core() const { return faulted_; }

    void wake(uint32_t core, uint64_t cycle, uint32_t value) override;

    /// Starts core `core` at `pc` from cycle `cycle` (what FETCH_EN does; tests call it directly).
    void start_core(uint32_t core, uint32_t pc, uint64_t cycle);
    /// By default a core's unhandled trap ends the run; tests may let the others go on.
    void set_stop_on_fault(bool stop) { stop_on_fault_ = stop; }

  private:
    void build_bus(uint32_t core, const ClusterParams& c, const ClusterSocView& soc);
    /// Priority among cores that are at the same cycle: round-robin, rotating each cycle.
    uint32_t rank(uint32_t core, uint64_t cycle) const {
        const uint32_t n = static_cast<uint32_t>(cores_.size());
        cycle -= epoch_base_;
        const uint32_t shift =
            rank_mask_ ? static_cast<uint32_t>(cycle) & rank_mask_ : static_cast<uint32_t>(cycle % n);
        return core >= shift ? core - shift : core + n - shift;
    }
    /// Where core i goes in order_: its cycle and its rank there.
    CoreOrder::Key order_key(uint32_t core) const {
        const uint64_t cycle = cores_[core]->hart().cycles;
        return {cycle, rank(core, cycle)};
    }
    /// After core i's cycles or state changed: puts it at its place in order_, or takes it out if it no
    /// longer runs.
    void reorder(uint32_t core);
    /// What order_ stands for, found by a scan of every core: the earliest running core other than
    /// `except` (-1: none). For the consistency check of debug builds.
    int earliest_by_scan(int except) const;
    bool order_matches_scan() const;
    void run_cores(uint64_t horizon);

    Scheduler& scheduler_;
    Engine& engine_;
    RunControl& run_;
    ClockDomain domain_;
    Ram l1_;
    Tcdm tcdm_;
    /// The cluster's one port into the SoC domain, shared by the cores, the icache and the DMA.
    SocBridge bridge_;
    Icache icache_;
    TasAlias tas_;
    ClusterCtrl ctrl_;
    RegisterFile icache_ctrl_;
    EventUnit eu_;
    Mchan dma_;
    std::vector<std::unique_ptr<Bus>> buses_;
    std::vector<std::unique_ptr<Ri5cyCore>> cores_;
    std::vector<CoreLife> life_;
    /// The running cores, earliest first (ties by rank): exactly those whose state is Running.
    CoreOrder order_;
    std::vector<CoreProbe> probes_; ///< what the registry's computed counters read, per core
    std::shared_ptr<const CodeRegions> code_regions_;
    std::vector<std::vector<CodeRegionProbe>> region_probes_; ///< per core, per region
    bool ever_started_ = false;
    uint64_t powered_cycle_ = 0; ///< the cluster cycle of the first core start
    int current_ = -1;           ///< the core being run, while it runs
    std::optional<uint32_t> faulted_;
    bool stop_on_fault_ = true;
    /// The first epoch boundary at or after `cycle`.
    uint64_t epoch_end_at_or_after(uint64_t cycle) const {
        return cycle <= epoch_base_
                   ? epoch_base_
                   : epoch_base_ + (cycle - epoch_base_ + lookahead_ - 1) / lookahead_ * lookahead_;
    }
    /// A core starts running: if it is the only one, epochs and round-robin turns count from here.
    void anchor_if_idle(uint32_t core, uint64_t cycle);

    uint64_t lookahead_ = 0; ///< cluster.sync_lookahead_cycles
    /// Epochs and round-robin turns count from the cycle at which the cluster last woke from
    /// idle (no core running), so that a task's timing does not depend on when it started.
    uint64_t epoch_base_ = 0;
    uint32_t rank_mask_ = 0; ///< cores - 1 when the core count is a power of two (rank() without a division)
};

} // namespace gap8
