#include "platform/gap8/soc.h"

#include <algorithm>

#include <fmt/format.h>

namespace gap8 {

namespace {

uint64_t hz(double mhz) { return static_cast<uint64_t>(mhz * 1e6 + 0.5); }

} // namespace

Gap8Soc::Gap8Soc(const Gap8Params& p, std::ostream* stdout_echo)
    : params_(p), fc_domain_("soc", hz(p.clocks.fc_mhz)), rom_("rom", p.memory.rom.size_bytes),
      fc_tcdm_("fc_tcdm", p.memory.fc_tcdm.size_bytes), l2_("l2", p.memory.l2.size_bytes),
      stdout_(stdout_echo), soc_ctrl_(run_), fc_timer_(fc_domain_), fc_icache_(p.fc.icache) {
    rom_.set_read_only();
    uint32_t hart_id = (p.fc.cluster_id << 5) | p.fc.core_id;
    fc_bus_ = std::make_unique<Bus>(BusClient{}, run_);
    fc_ = std::make_unique<Ri5cyCore>("fc", *fc_bus_, p.fc.timing, fc_icache_, hart_id);
    // The bus adds latencies to the FC's own counters.
    Hart& h = fc_->hart();
    fc_bus_->set_client(BusClient{.cycles = &h.cycles,
                                  .cycle_limit = &h.cycle_limit,
                                  .stop_flags = &h.stop_flags,
                                  .domain = &fc_domain_,
                                  .id = hart_id});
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

    cluster_ = std::make_unique<Cluster>(engine_, p.cluster, p.clocks.cl_mhz, run_,
                                         ClusterSocView{.l2 = &l2_,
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

TimePs Gap8Soc::fc_time() const { return fc_domain_.time_of_cycle(fc_->hart().cycles); }

void Gap8Soc::wake(uint32_t /*core*/, uint64_t cycle, uint32_t value) {
    if (!fc_sleeping_) return;
    fc_->wake(cycle, value);
    fc_sleeping_ = false;
    cluster_->stop(); // the FC runs again: the cluster must not run ahead of it
}

void Gap8Soc::load(const loader::ElfImage& image) {
    // Check everything before writing anything: a program that does not fit is not half loaded.
    for (size_t i = 0; i < image.segments.size(); ++i) {
        const loader::Segment& s = image.segments[i];
        Region* r = fc_bus_->find(s.paddr, std::max<uint32_t>(s.mem_size, 1));
        if (!r || !r->ram)
            throw LoadError(fmt::format(
                "{}: segment {} at 0x{:08x}..0x{:08x} ({} bytes) is outside the simulated "
                "memory (L2 0x{:08x}..0x{:08x}, FC TCDM 0x{:08x}..0x{:08x})",
                image.path, i, s.paddr, uint64_t(s.paddr) + s.mem_size, s.mem_size, params_.memory.l2.base,
                uint64_t(params_.memory.l2.base) + params_.memory.l2.size_bytes, params_.memory.fc_tcdm.base,
                uint64_t(params_.memory.fc_tcdm.base) + params_.memory.fc_tcdm.size_bytes));
    }
    for (const loader::Segment& s : image.segments) {
        Region* r = fc_bus_->find(s.paddr, std::max<uint32_t>(s.mem_size, 1));
        uint32_t off = s.paddr - r->base;
        r->ram->write_block(off, s.bytes);
        r->ram->fill(off + uint32_t(s.bytes.size()), s.mem_size - uint32_t(s.bytes.size()), 0);
    }
    if (auto tohost = image.symbol("tohost")) fc_bus_->watch_tohost(*tohost);
    fc_->reset(image.entry);
}

RunResult Gap8Soc::run(uint64_t max_fc_cycles, const Progress& progress, uint64_t progress_cycles) {
    const uint64_t batch_cycles = progress_cycles ? progress_cycles : (uint64_t{1} << 24);
    const TimePs batch_ps = fc_domain_.time_of_cycle(batch_cycles) - fc_domain_.time_of_cycle(0);
    const TimePs window_ps = TimePs{params_.cluster.sync_window_ns} * 1000;
    // No limit (or one so far out that picoseconds would overflow): never.
    const TimePs max_ps =
        max_fc_cycles >= (uint64_t{1} << 40) ? kTimeNever : fc_domain_.time_of_cycle(max_fc_cycles);
    Hart& h = fc_->hart();
    TimePs next_progress_ps = fc_time() + batch_ps;
    bool max_reached = false, deadlock = false;

    for (;;) {
        if (run_.halted || fc_->fault() || cluster_->faulted_core()) break;
        const bool cluster_busy = cluster_->busy();
        if (fc_sleeping_ && !cluster_busy) {
            deadlock = true;
            break;
        }
        TimePs until = 0;
        if (!fc_sleeping_) {
            if (h.cycles >= max_fc_cycles) {
                max_reached = true;
                break;
            }
            // Alone, the FC runs a whole batch; with the cluster running, one window ahead of it.
            TimePs stop_ps = std::min(next_progress_ps, max_ps);
            if (cluster_busy) stop_ps = std::min(stop_ps, fc_time() + window_ps);
            const uint64_t limit = std::max(fc_domain_.cycle_at(stop_ps), h.cycles + 1);
            const Ri5cyCore::Stop stop = fc_->run(std::min(limit, max_fc_cycles));
            if (stop == Ri5cyCore::Stop::Fault || run_.halted) break;
            if (stop == Ri5cyCore::Stop::Sleep) fc_sleeping_ = true;
            until = fc_sleeping_ ? std::min(next_progress_ps, max_ps) : fc_time();
        } else {
            until = std::min(next_progress_ps, max_ps);
        }
        // The cluster catches up with the FC (or, while the FC sleeps, runs until it wakes it).
        cluster_->run_until(until);
        const TimePs now = fc_sleeping_ ? std::max(until, fc_time()) : fc_time();
        if (now >= next_progress_ps) {
            if (progress) progress(h.cycles);
            next_progress_ps = now + batch_ps;
        }
        if (fc_sleeping_ && cluster_->busy() && now >= max_ps && cluster_->earliest_core_time() >= max_ps) {
            max_reached = true;
            break;
        }
    }
    stdout_.flush();

    RunResult r;
    TimePs end = fc_time();
    if (const TimePs cl = cluster_->earliest_core_time(); fc_sleeping_ && cl != kTimeNever) end = std::max(end, cl);
    if (fc_sleeping_ && fc_domain_.cycle_at(end) > h.cycles) {
        h.stats.sleep_cycles += fc_domain_.cycle_at(end) - h.cycles;
        h.cycles = fc_domain_.cycle_at(end);
    }
    cluster_->finish(end);
    r.fc_cycles = h.cycles;
    r.time_ps = end;
    if (run_.halted) {
        r.end = RunResult::End::Exited;
        r.exit_code = run_.exit_code;
        r.exit_how = run_.how;
    } else if (fc_->fault()) {
        r.end = RunResult::End::Fault;
        r.fault = fc_->fault();
        r.fault_core = "fc";
    } else if (auto c = cluster_->faulted_core()) {
        r.end = RunResult::End::Fault;
        r.fault = cluster_->core(*c).fault();
        r.fault_core = cluster_->core(*c).name();
    } else if (deadlock) {
        r.end = RunResult::End::Deadlock;
    } else {
        (void)max_reached;
        r.end = RunResult::End::MaxCycles;
    }
    return r;
}

} // namespace gap8
