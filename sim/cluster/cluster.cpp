#include "sim/cluster/cluster.h"

#include <algorithm>
#include <cassert>

#include <fmt/format.h>

#include "sim/dma/mchan_activity.h"
#include "sim/mem/mem_activity.h"

namespace gap8 {

namespace {

uint64_t hz(double mhz) { return static_cast<uint64_t>(mhz * 1e6 + 0.5); }

} // namespace

Cluster::Cluster(Scheduler& scheduler, const ClusterParams& c, double clock_mhz, RunControl& run,
                 const ClusterSocView& soc)
    : scheduler_(scheduler), engine_(scheduler.engine()), run_(run), domain_("cluster", hz(clock_mhz)),
      l1_("l1", c.tcdm.size_bytes), tcdm_(l1_, c.tcdm_banks), bridge_(c.soc_bridge, domain_, *soc.soc_domain),
      icache_(c.icache), tas_(tcdm_, domain_),
      ctrl_(domain_, c.cores,
            [this](uint32_t core, uint32_t pc, uint64_t cycle) { start_core(core, pc, cycle); }),
      icache_ctrl_("icache_ctrl", c.icache_ctrl.size_bytes),
      eu_("event_unit", domain_, c.eu, c.cluster_id, c.cores, *this),
      dma_(engine_, domain_, c.dma_engine, tcdm_, c.tcdm.base, c.alias_base, *soc.l2, soc.l2_window.base,
           bridge_, *this,
           [this](uint32_t core_mask, uint32_t events, uint64_t cycle) {
               eu_.trigger(core_mask, events, cycle);
           }),
      life_(c.cores), order_(c.cores) {
    for (uint32_t i = 0; i < c.cores; ++i)
        build_bus(i, c, soc);
    if ((c.cores & (c.cores - 1)) == 0) rank_mask_ = c.cores - 1;
    icache_.refill_through(&bridge_, c.soc_bridge.l2_latency_soc_cycles);
    lookahead_ = c.sync_lookahead_cycles;
}

void Cluster::build_bus(uint32_t i, const ClusterParams& c, const ClusterSocView& soc) {
    const uint32_t hart_id = (c.cluster_id << 5) | i;
    auto bus = std::make_unique<Bus>(BusClient{}, run_);
    auto core = std::make_unique<Ri5cyCore>(fmt::format("cl{}", i), *bus, c.timing, icache_, hart_id);
    Hart& h = core->hart();
    bus->set_client(BusClient{
        .cycles = &h.cycles, .clock = &h.clock, .domain = &domain_, .id = hart_id, .yield_on_device = true});

    // The cluster window, at its global address and at the cluster alias (gap8.md A3).
    for (uint32_t base : {c.tcdm.base, c.alias_base}) {
        const uint32_t shift = base - c.tcdm.base; // 0, or alias - global
        bus->add({.name = shift ? "l1_alias" : "l1",
                  .base = c.tcdm.base + shift,
                  .size = c.tcdm.size_bytes,
                  .latency_cycles = c.tcdm.latency_cycles,
                  .ram = &l1_,
                  .tcdm = &tcdm_});
        // The alias windows get names of their own: one name per region and bus (the activity registry).
        auto device = [&](const char* name, const RegionParams& r, Device& dev) {
            bus->add({.name = shift ? std::string(name) + "_alias" : std::string(name),
                      .base = r.base + shift,
                      .size = r.size_bytes,
                      .latency_cycles = r.latency_cycles,
                      .device = &dev});
        };
        device("l1_tas", {c.tcdm.base + c.tas_offset, c.tcdm.size_bytes, c.tcdm.latency_cycles}, tas_);
        device("cluster_ctrl", c.ctrl, ctrl_);
        device("event_unit", c.event_unit, eu_.global());
        device("icache_ctrl", c.icache_ctrl, icache_ctrl_);
        device("dma", c.dma, dma_.global());
        device("demux_event_unit", c.demux_event_unit, eu_.demux());
        device("demux_dma", c.demux_dma, dma_.demux());
        if (c.alias_base == c.tcdm.base) break;
    }
    // Outside the cluster: through the SoC bridge, on the SoC clock (soc_bridge.h).
    const SocBridgeParams& b = c.soc_bridge;
    bus->add({.name = "l2",
              .base = soc.l2_window.base,
              .size = soc.l2_window.size_bytes,
              .ram = soc.l2,
              .external = true,
              .cached_fetch = true,
              .bridge = &bridge_,
              .soc_latency_cycles = b.l2_latency_soc_cycles});
    if (soc.fc_tcdm) // reached like L2 from the cluster (the same SoC interconnect, A5)
        bus->add({.name = "fc_tcdm",
                  .base = soc.fc_tcdm_window.base,
                  .size = soc.fc_tcdm_window.size_bytes,
                  .ram = soc.fc_tcdm,
                  .external = true,
                  .bridge = &bridge_,
                  .soc_latency_cycles = b.l2_latency_soc_cycles});
    auto soc_device = [&](const char* name, const RegionParams& r, Device* dev) {
        if (dev)
            bus->add({.name = name,
                      .base = r.base,
                      .size = r.size_bytes,
                      .device = dev,
                      .bridge = &bridge_,
                      .soc_latency_cycles = b.apb_latency_soc_cycles});
    };
    soc_device("stdout", soc.stdout_window, soc.stdout_);
    soc_device("soc_ctrl", soc.soc_ctrl_window, soc.soc_ctrl);
    soc_device("gpio", soc.gpio_window, soc.gpio);
    soc_device("fc_event_unit", soc.fc_event_unit_window, soc.fc_event_unit);

    buses_.push_back(std::move(bus));
    cores_.push_back(std::move(core));
}

void Cluster::anchor_if_idle(uint32_t core, uint64_t cycle) {
    // order_ holds the running cores: is any other than `core` in it? (If not, it holds at most `core`,
    // which the caller places again, so no rank in it is left stale.)
    if (order_.size() > (order_.contains(core) ? 1u : 0u)) return;
    epoch_base_ = cycle;
}

void Cluster::reorder(uint32_t core) {
    if (life_[core].state == CoreState::Running)
        order_.place(core, order_key(core));
    else
        order_.erase(core);
}

void Cluster::start_core(uint32_t i, uint32_t pc, uint64_t cycle) {
    if (life_[i].state == CoreState::Stopped) return;
    Ri5cyCore& c = *cores_[i];
    c.start(pc, cycle);
    anchor_if_idle(i, c.hart().cycles);
    if (c.hart().stats.instructions() == 0) life_[i].start_cycle = c.hart().cycles; // its first start
    life_[i].state = CoreState::Running;
    reorder(i);
    if (!ever_started_) powered_cycle_ = c.hart().cycles; // the FC's first FETCH_EN powers the cluster up
    ever_started_ = true;
}

uint64_t Cluster::powered_cycles(TimePs at) const {
    if (!ever_started_) return 0;
    uint64_t now = 0;
    if (at == kTimeNever)
        for (const auto& c : cores_)
            now = std::max(now, c->hart().cycles);
    else
        now = domain_.cycle_at(at);
    return now > powered_cycle_ ? now - powered_cycle_ : 0;
}

void Cluster::wake(uint32_t i, uint64_t cycle, uint32_t value) {
    if (life_[i].state != CoreState::Sleeping) return;
    cores_[i]->wake(cycle, value);
    anchor_if_idle(i, cores_[i]->hart().cycles);
    life_[i].state = CoreState::Running;
    reorder(i);
    // The core being run must not pass the woken one's first memory access.
    if (current_ >= 0 && static_cast<uint32_t>(current_) != i) {
        Hart& h = cores_[current_]->hart();
        uint64_t at = cores_[i]->hart().cycles;
        uint64_t limit = at + (rank(current_, at) < rank(i, at) ? 1 : 0);
        h.strict_sync_limit = std::min(h.strict_sync_limit, limit);
        if (!lookahead_) h.mem_sync_limit = std::min(h.mem_sync_limit, limit);
    }
}

int Cluster::earliest_by_scan(int except) const {
    int best = -1;
    for (uint32_t i = 0; i < cores_.size(); ++i) {
        if (life_[i].state != CoreState::Running || static_cast<int>(i) == except) continue;
        const uint64_t ci = cores_[i]->hart().cycles;
        const uint64_t cb = best < 0 ? 0 : cores_[best]->hart().cycles;
        if (best < 0 || ci < cb || (ci == cb && rank(i, ci) < rank(best, cb))) best = static_cast<int>(i);
    }
    return best;
}

bool Cluster::order_matches_scan() const {
    uint32_t running = 0;
    for (uint32_t i = 0; i < cores_.size(); ++i)
        running += life_[i].state == CoreState::Running ? 1 : 0;
    const int first = order_.first();
    return order_.size() == running && first == earliest_by_scan(-1) &&
           (first < 0 || order_.second() == earliest_by_scan(first));
}

TimePs Cluster::time() const {
    const int c = order_.first();
    return c < 0 ? kTimeNever : domain_.time_of_cycle(cores_[c]->hart().cycles);
}

void Cluster::run_cores(uint64_t horizon) {
    // Engine events run between the cluster's runs, never inside one: while nothing is scheduled the
    // next event can only move later (a cancel), so `horizon`, which only comes down, stays as it is.
    uint64_t schedules_seen = ~uint64_t{0};
    for (;;) {
        if (scheduler_.preempted() || run_.halted || faulted_) return;
        assert(order_matches_scan());
        const int c = order_.first();
        if (c < 0) return;
        Hart& h = cores_[c]->hart();
        // A device access may have scheduled an engine event: the cores stop there.
        if (engine_.schedules() != schedules_seen) {
            schedules_seen = engine_.schedules();
            const TimePs next_event = engine_.next_event_time();
            if (next_event != kTimeNever) horizon = std::min(horizon, domain_.cycle_at(next_event));
        }
        if (h.cycles >= horizon) return;
        // With a look-ahead, the cores run epoch by epoch: each to the end of the earliest core's
        // epoch, RAM accesses in any order inside it, device accesses in strict time order.
        const uint64_t limit = lookahead_ ? std::min(horizon, epoch_end_at_or_after(h.cycles + 1)) : horizon;
        const int second = order_.second();
        if (second >= 0) {
            const CoreOrder::Key& next = order_.key(second); // its cycle and rank, as they are now
            h.strict_sync_limit = next.cycle + (rank(c, next.cycle) < next.rank ? 1 : 0);
            h.mem_sync_limit = lookahead_ ? ~uint64_t{0} : h.strict_sync_limit;
        } else {
            h.strict_sync_limit = h.mem_sync_limit = ~uint64_t{0};
        }
        current_ = c;
        const Ri5cyCore::Stop stop = cores_[c]->run(limit);
        current_ = -1;
        switch (stop) {
        case Ri5cyCore::Stop::Sleep: life_[c].state = CoreState::Sleeping; break;
        case Ri5cyCore::Stop::Fault:
            life_[c].state = CoreState::Stopped;
            if (!stop_on_fault_) break;
            faulted_ = static_cast<uint32_t>(c);
            reorder(c);
            return;
        case Ri5cyCore::Stop::Debug: return; // the debugger ends the run (kill): the scheduler sees why
        case Ri5cyCore::Stop::Halted:
        case Ri5cyCore::Stop::Limit:
        case Ri5cyCore::Stop::Yield:
        case Ri5cyCore::Stop::Sync: break;
        }
        reorder(c); // the core that ran goes back to its place (often the first again: it runs on)
    }
}

TimePs Cluster::stop_point(TimePs until) const {
    if (!lookahead_ || until == kTimeNever) return until;
    return domain_.time_of_cycle(epoch_end_at_or_after(domain_.cycle_at(until)));
}

void Cluster::register_activity(ActivityRegistry& reg) {
    probes_.clear();
    for (uint32_t i = 0; i < cores_.size(); ++i)
        probes_.push_back({.core = cores_[i].get(), .domain = &domain_, .life = &life_[i]});
    for (uint32_t i = 0; i < cores_.size(); ++i) {
        const std::string core = fmt::format("cluster/core{}", i);
        register_core_activity(reg, core, probes_[i]);
        register_bus_activity(reg, *buses_[i], core);
    }
    register_tcdm_activity(reg, tcdm_, "cluster/tcdm");
    register_icache_activity(reg, icache_, "cluster/icache");
    register_soc_bridge_activity(reg, bridge_, "cluster/soc_bridge");
    register_mchan_activity(reg, dma_, "cluster/dma");
    reg.add_computed(
        "cluster/powered_cycles", ActivityUnit::Cycles,
        [](const void* c, TimePs at) { return static_cast<const Cluster*>(c)->powered_cycles(at); }, this);
}

void Cluster::set_code_regions(std::shared_ptr<const CodeRegions> table) {
    code_regions_ = std::move(table);
    for (auto& c : cores_)
        c->set_code_regions(code_regions_.get());
}

void Cluster::register_code_region_activity(ActivityRegistry& reg) {
    region_probes_.clear();
    for (const CoreProbe& p : probes_)
        region_probes_.push_back(code_region_probes(p));
    for (uint32_t i = 0; i < region_probes_.size(); ++i)
        gap8::register_code_region_activity(reg, fmt::format("cluster/core{}", i), region_probes_[i]);
}

void Cluster::settle(TimePs t) {
    const uint64_t cycle = domain_.cycle_at(t);
    for (uint32_t i = 0; i < cores_.size(); ++i)
        if (life_[i].state == CoreState::Sleeping) cores_[i]->settle_sleep(cycle);
}

} // namespace gap8
