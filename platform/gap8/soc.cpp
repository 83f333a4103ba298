#include "platform/gap8/soc.h"

#include <gap8/regs.h>

#include "sim/mem/mem_activity.h"
#include "sim/udma/udma_activity.h"

namespace gap8 {

namespace {

uint64_t hz(double mhz) { return static_cast<uint64_t>(mhz * 1e6 + 0.5); }

} // namespace

Gap8Soc::Gap8Soc(const Gap8Params& p, std::ostream* stdout_echo)
    : params_(p), scheduler_(run_), fc_domain_("soc", hz(p.clocks.fc_mhz)),
      rom_("rom", p.memory.rom.size_bytes), fc_tcdm_("fc_tcdm", p.memory.fc_tcdm.size_bytes),
      l2_("l2", p.memory.l2.size_bytes), stdout_(stdout_echo), soc_ctrl_(run_), fc_timer_(fc_domain_),
      fc_icache_(p.fc.icache) {
    rom_.set_read_only();
    uint32_t hart_id = (p.fc.cluster_id << 5) | p.fc.core_id;
    fc_bus_ = std::make_unique<Bus>(BusClient{}, run_);
    fc_ = std::make_unique<Ri5cyCore>("fc", *fc_bus_, p.fc.timing, fc_icache_, hart_id);
    // The bus adds latencies to the FC's own counters.
    Hart& h = fc_->hart();
    fc_bus_->set_client(
        BusClient{.cycles = &h.cycles, .clock = &h.clock, .domain = &fc_domain_, .id = hart_id});
    fc_eu_ = std::make_unique<EventUnit>("fc_event_unit", fc_domain_, p.cluster.eu, p.fc.cluster_id, 1,
                                         static_cast<CoreWaker&>(*this));

    // The FC's view of the memory map (gap8.md A3). Code in L2 and ROM is fetched
    // through the FC instruction cache; FC TCDM is next to the core.
    const MemoryParams& m = p.memory;
    fc_bus_->add({.name = "fc_tcdm",
                  .base = m.fc_tcdm.base,
                  .size = m.fc_tcdm.size_bytes,
                  .latency_cycles = m.fc_tcdm.latency_cycles,
                  .ram = &fc_tcdm_});
    fc_bus_->add({.name = "l2",
                  .base = m.l2.base,
                  .size = m.l2.size_bytes,
                  .latency_cycles = m.l2.latency_cycles,
                  .ram = &l2_,
                  .external = true,
                  .cached_fetch = true});
    fc_bus_->add({.name = "rom",
                  .base = m.rom.base,
                  .size = m.rom.size_bytes,
                  .latency_cycles = m.rom.latency_cycles,
                  .ram = &rom_,
                  .external = true,
                  .cached_fetch = true});
    fc_bus_->add({.name = "fc_tcdm_alias",
                  .base = m.fc_tcdm_alias_base,
                  .size = m.fc_tcdm.size_bytes,
                  .latency_cycles = m.fc_tcdm.latency_cycles,
                  .ram = &fc_tcdm_});
    const PeripheralParams& io = p.periph;
    auto device = [&](const char* name, const RegionParams& r, Device& dev) {
        fc_bus_->add({.name = name,
                      .base = r.base,
                      .size = r.size_bytes,
                      .latency_cycles = r.latency_cycles,
                      .device = &dev});
    };
    device("stdout", io.stdout_, stdout_);
    device("soc_ctrl", io.soc_ctrl, soc_ctrl_);
    device("gpio", io.gpio, gpio_);
    device("fc_timer", io.fc_timer, fc_timer_);
    device("fc_event_unit", io.fc_event_unit, fc_eu_->global());
    device("fc_demux_event_unit", io.fc_demux_event_unit, fc_eu_->demux());
    // The uDMA runs on the SoC clock; L3 is behind it, on no core's bus. Its end-of-transfer SoC events
    // reach the FC's event unit on the SoC-event line (the SoC event FIFO is not modelled).
    udma_ = std::make_unique<Udma>(scheduler_.engine(), fc_domain_, io.hyper, l2_, m.l2.base,
                                   [this](uint32_t /*soc_event*/, uint64_t cycle) {
                                       fc_eu_->trigger(1, 1u << GAP8_EVENT_FC_SOC, cycle);
                                   });
    device("udma", io.udma, *udma_);

    cluster_ = std::make_unique<Cluster>(scheduler_, p.cluster, p.clocks.cl_mhz, run_,
                                         ClusterSocView{.soc_domain = &fc_domain_,
                                                        .l2 = &l2_,
                                                        .l2_window = p.memory.l2,
                                                        .fc_tcdm = &fc_tcdm_,
                                                        .fc_tcdm_window = p.memory.fc_tcdm,
                                                        .stdout_ = &stdout_,
                                                        .stdout_window = io.stdout_,
                                                        .soc_ctrl = &soc_ctrl_,
                                                        .soc_ctrl_window = io.soc_ctrl,
                                                        .gpio = &gpio_,
                                                        .gpio_window = io.gpio,
                                                        .fc_event_unit = &fc_eu_->global(),
                                                        .fc_event_unit_window = io.fc_event_unit});
    map_cluster_for_fc();

    // Time: the FC leads, the cluster follows, at most one sync window apart while both run.
    fc_agent_ = std::make_unique<CoreAgent>(*fc_, fc_domain_);
    scheduler_.set_leader(*fc_agent_);
    scheduler_.add_follower(*cluster_);
    scheduler_.set_run_ahead(TimePs{p.cluster.sync_window_ns} * 1000);
    progress_hook_.set_action([this](TimePs) {
        if (progress_) progress_(fc_->hart().cycles);
    });
    scheduler_.add_hook(progress_hook_);

    // Activity: every component's counters, once the chip is wired.
    register_core_activity(activity_, "fc", fc_agent_->probe());
    register_bus_activity(activity_, *fc_bus_, "fc");
    register_icache_activity(activity_, fc_icache_, "fc/icache");
    cluster_->register_activity(activity_);
    register_udma_activity(activity_, *udma_, "udma/hyper");
}

// The FC reaches the cluster's L1 and peripherals through the SoC-to-cluster port (axi_ico),
// across the clock domains. Accesses to the cluster's devices end the FC's batch so that the
// cluster sees them (e.g. FETCH_EN) before the FC runs ahead.
void Gap8Soc::map_cluster_for_fc() {
    const ClusterParams& c = params_.cluster;
    const uint32_t latency = c.fc_access_latency_cycles + c.fc_clock_crossing_cycles;
    fc_bus_->add({.name = "cl_l1",
                  .base = c.tcdm.base,
                  .size = c.tcdm.size_bytes,
                  .latency_cycles = latency,
                  .ram = &cluster_->l1(),
                  .external = true});
    auto device = [&](const char* name, const RegionParams& r, Device& dev) {
        fc_bus_->add({.name = name,
                      .base = r.base,
                      .size = r.size_bytes,
                      .latency_cycles = latency,
                      .device = &dev,
                      .external = true,
                      .yields = true});
    };
    device("cl_ctrl", c.ctrl, cluster_->ctrl());
    device("cl_event_unit", c.event_unit, cluster_->event_unit().global());
    device("cl_icache_ctrl", c.icache_ctrl, cluster_->icache_ctrl());
    device("cl_dma", c.dma, cluster_->dma().global());
}

void Gap8Soc::wake(uint32_t /*core*/, uint64_t cycle, uint32_t value) {
    // The FC runs again: the cluster must not run ahead of it.
    if (fc_agent_->wake(cycle, value)) scheduler_.preempt();
}

void Gap8Soc::load(const loader::ElfImage& image) {
    load_image(*fc_bus_, image);
    fc_->reset(image.entry);
}

void Gap8Soc::set_code_regions(std::shared_ptr<const CodeRegions> table) {
    if (code_regions_) throw std::logic_error("Gap8Soc::set_code_regions: a table is installed already");
    if (!table) throw std::logic_error("Gap8Soc::set_code_regions: no table");
    code_regions_ = std::move(table);
    fc_->set_code_regions(code_regions_.get());
    fc_region_probes_ = code_region_probes(fc_agent_->probe());
    register_code_region_activity(activity_, "fc", fc_region_probes_);
    cluster_->set_code_regions(code_regions_);
    cluster_->register_code_region_activity(activity_);
}

RunResult Gap8Soc::run(uint64_t max_fc_cycles, const Progress& progress, uint64_t progress_cycles) {
    progress_ = progress;
    if (!progress_hook_.armed()) {
        const uint64_t batch_cycles = progress_cycles ? progress_cycles : (uint64_t{1} << 24);
        const TimePs batch_ps = fc_domain_.time_of_cycle(batch_cycles) - fc_domain_.time_of_cycle(0);
        progress_hook_.arm(fc_agent_->time() + batch_ps, batch_ps);
    }
    // No limit (or one so far out that picoseconds would overflow): never.
    const TimePs max_ps =
        max_fc_cycles >= (uint64_t{1} << 40) ? kTimeNever : fc_domain_.time_of_cycle(max_fc_cycles);
    const StopReason stop = scheduler_.run(max_ps);
    stdout_.flush();

    RunResult r;
    r.end = stop;
    r.fc_cycles = fc_->hart().cycles;
    r.time_ps = scheduler_.stop_time();
    if (stop == StopReason::Exited) {
        r.exit_code = run_.exit_code;
        r.exit_how = run_.how;
    } else if (stop == StopReason::Fault) {
        if (fc_->fault()) {
            r.fault = fc_->fault();
            r.fault_core = "fc";
        } else if (auto c = cluster_->faulted_core()) {
            r.fault = cluster_->core(*c).fault();
            r.fault_core = cluster_->core(*c).name();
        }
    }
    last_result_ = r;
    return r;
}

} // namespace gap8
