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
      stdout_(stdout_echo), soc_ctrl_(run_), fc_timer_(fc_domain_),
      fc_step_(Event::bind<Gap8Soc, &Gap8Soc::on_fc_step>(this)) {
    rom_.set_read_only();
    uint32_t hart_id = (p.fc.cluster_id << 5) | p.fc.core_id;
    fc_bus_ = std::make_unique<Bus>(BusClient{nullptr, nullptr, &fc_domain_, hart_id}, run_);
    fc_ = std::make_unique<Ri5cyCore>("fc", *fc_bus_, p.fc.timing, p.fc.icache, hart_id);
    // The bus adds latencies to the FC's own counters.
    fc_bus_->set_client(BusClient{&fc_->hart().cycles, &fc_->hart().cycle_limit, &fc_domain_, hart_id});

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

void Gap8Soc::on_fc_step() {
    Hart& h = fc_->hart();
    uint64_t limit = std::min(max_fc_cycles_, h.cycles + batch_cycles_);
    TimePs next = engine_.next_event_time();
    if (next != kTimeNever) limit = std::min(limit, std::max(fc_domain_.cycle_at(next), h.cycles + 1));
    last_stop_ = fc_->run(limit);
    if (last_stop_ == Ri5cyCore::Stop::Limit && h.cycles < max_fc_cycles_)
        engine_.schedule_at_cycle(fc_step_, fc_domain_, h.cycles);
    engine_.stop(); // back to run(), which reports progress and goes on while the FC has work
}

RunResult Gap8Soc::run(uint64_t max_fc_cycles, const Progress& progress, uint64_t progress_cycles) {
    max_fc_cycles_ = max_fc_cycles;
    batch_cycles_ = progress_cycles ? progress_cycles : (1ull << 24);
    Hart& h = fc_->hart();
    engine_.schedule_at_cycle(fc_step_, fc_domain_, h.cycles);
    for (;;) {
        engine_.run();
        if (!fc_step_.scheduled() || run_.halted) break;
        if (progress) progress(h.cycles);
    }
    stdout_.flush();

    RunResult r;
    r.fc_cycles = h.cycles;
    r.time_ps = fc_domain_.time_of_cycle(h.cycles);
    if (run_.halted) {
        r.end = RunResult::End::Exited;
        r.exit_code = run_.exit_code;
        r.exit_how = run_.how;
    } else if (last_stop_ == Ri5cyCore::Stop::Fault) {
        r.end = RunResult::End::Fault;
        r.fault = fc_->fault();
    } else {
        r.end = RunResult::End::MaxCycles;
    }
    return r;
}

} // namespace gap8
