#include "platform/gap8/load_params.h"

#include <array>
#include <string>

#include <fmt/format.h>

namespace gap8 {
namespace {

using config::Config;

uint32_t u32(const Config& cfg, const std::string& path) {
    // The schema bounds every UInt key to 32 bits.
    return static_cast<uint32_t>(cfg.get_uint(path));
}

RegionParams region(const Config& cfg, const std::string& group) {
    return {.base = u32(cfg, group + ".base"),
            .size_bytes = u32(cfg, group + ".size_bytes"),
            .latency_cycles = u32(cfg, group + ".latency_cycles")};
}

IcacheParams icache(const Config& cfg, const std::string& g) {
    const IcacheParams ic{.enabled = cfg.get_bool(g + ".enabled"),
                          .size_bytes = u32(cfg, g + ".size_bytes"),
                          .ways = u32(cfg, g + ".ways"),
                          .line_bytes = u32(cfg, g + ".line_bytes"),
                          .refill_latency_cycles = u32(cfg, g + ".refill_latency_cycles")};
    // All three are powers of two (schema), so sets = size / (ways * line) is one if it is >= 1.
    if (uint64_t{ic.ways} * ic.line_bytes > ic.size_bytes)
        throw cfg.error(g + ".size_bytes", fmt::format("{} bytes cannot hold one set of {} ways x {} B lines",
                                                       ic.size_bytes, ic.ways, ic.line_bytes));
    return ic;
}

CoreTimingParams timing(const Config& cfg) {
    const auto t = [&](const char* name) { return u32(cfg, std::string("fc.timing.") + name); };
    return {.alu_cycles = t("alu_cycles"),
            .mul_cycles = t("mul_cycles"),
            .mulh_cycles = t("mulh_cycles"),
            .div_base_cycles = t("div_base_cycles"),
            .div_by_zero_cycles = t("div_by_zero_cycles"),
            .load_cycles = t("load_cycles"),
            .store_cycles = t("store_cycles"),
            .load_use_stall_cycles = t("load_use_stall_cycles"),
            .branch_taken_cycles = t("branch_taken_cycles"),
            .branch_not_taken_cycles = t("branch_not_taken_cycles"),
            .jal_cycles = t("jal_cycles"),
            .jalr_cycles = t("jalr_cycles"),
            .jalr_dependency_stall_cycles = t("jalr_dependency_stall_cycles"),
            .csr_slow_cycles = t("csr_slow_cycles"),
            .csr_fast_cycles = t("csr_fast_cycles"),
            .fence_i_cycles = t("fence_i_cycles"),
            .system_cycles = t("system_cycles"),
            .unaligned_target_cycles = t("unaligned_target_cycles"),
            .mac_cycles = t("mac_cycles"),
            .simd_cycles = t("simd_cycles"),
            .hwloop_setup_cycles = t("hwloop_setup_cycles"),
            .elw_extra_cycles = t("elw_extra_cycles")};
}

ClusterParams cluster(const Config& cfg) {
    const auto c = [&](const char* name) { return u32(cfg, std::string("cluster.") + name); };
    ClusterParams p;
    p.cores = c("cores");
    p.cluster_id = c("cluster_id");
    p.tcdm = region(cfg, "cluster.tcdm");
    p.tcdm_banks = c("tcdm.banks");
    p.tas_offset = c("tcdm.tas_offset");
    p.alias_base = c("alias_base");
    p.ctrl = region(cfg, "cluster.ctrl");
    p.event_unit = region(cfg, "cluster.event_unit");
    p.icache_ctrl = region(cfg, "cluster.icache_ctrl");
    p.dma = region(cfg, "cluster.dma");
    p.demux_event_unit = region(cfg, "cluster.demux_event_unit");
    p.demux_dma = region(cfg, "cluster.demux_dma");
    p.l2_latency_cycles = c("l2_latency_cycles");
    p.soc_periph_latency_cycles = c("soc_periph_latency_cycles");
    p.clock_crossing_cycles = c("clock_crossing_cycles");
    p.fc_access_latency_cycles = c("fc_access_latency_cycles");
    p.fc_clock_crossing_cycles = c("fc_clock_crossing_cycles");
    p.sync_window_ns = c("sync_window_ns");
    p.sync_lookahead_cycles = c("sync_lookahead_cycles");
    p.icache = icache(cfg, "cluster.icache");
    p.eu = {.wait_request_latency_cycles = c("event_unit.wait_request_latency_cycles"),
            .wakeup_latency_cycles = c("event_unit.wakeup_latency_cycles"),
            .barriers = c("event_unit.barriers"),
            .dispatch_fifo_depth = c("event_unit.dispatch_fifo_depth"),
            .mutexes = c("event_unit.mutexes")};
    p.dma_engine = {.counters = c("dma.counters"),
                    .max_burst_bytes = c("dma.max_burst_bytes"),
                    .max_outstanding_bursts = c("dma.max_outstanding_bursts"),
                    .ext_bandwidth_bytes_per_cycle = c("dma.ext_bandwidth_bytes_per_cycle"),
                    .ext_latency_cycles = c("dma.ext_latency_cycles"),
                    .l1_ports_per_direction = c("dma.l1_ports_per_direction"),
                    .command_latency_cycles = c("dma.command_latency_cycles")};
    return p;
}

/// One address window to check, with the keys that place it.
struct Window {
    const char* name;      ///< group, e.g. "memory.l2"
    const char* base_path; ///< the key its base comes from
    const char* size_path; ///< the key its size comes from
    uint32_t base;
    uint32_t size_bytes;

    uint64_t end() const { return uint64_t{base} + size_bytes; }
    bool user_set(const Config& cfg) const { return !cfg.from_base(base_path) || !cfg.from_base(size_path); }
    /// The key to blame: the one an overlay or -p changed, else the base.
    const char* key(const Config& cfg) const {
        return cfg.from_base(base_path) && !cfg.from_base(size_path) ? size_path : base_path;
    }
    std::string range() const { return fmt::format("[0x{:X}, 0x{:X})", base, end()); }
};

/// Reports two overlapping windows, blaming the one the user changed rather than the base file's.
[[noreturn]] void overlap(const Config& cfg, const Window& a, const Window& b) {
    const bool blame_b = !a.user_set(cfg) && b.user_set(cfg);
    const Window& moved = blame_b ? b : a;
    const Window& other = blame_b ? a : b;
    throw cfg.error(moved.key(cfg), fmt::format("{} {} overlaps {} {} set at {}", moved.name, moved.range(),
                                                other.name, other.range(), cfg.origin(other.key(cfg))));
}

void check_address_map(const Config& cfg, const Gap8Params& p) {
    const MemoryParams& m = p.memory;
    const PeripheralParams& io = p.periph;
    const std::array windows = {
        Window{"memory.rom", "memory.rom.base", "memory.rom.size_bytes", m.rom.base, m.rom.size_bytes},
        Window{"memory.fc_tcdm", "memory.fc_tcdm.base", "memory.fc_tcdm.size_bytes", m.fc_tcdm.base,
               m.fc_tcdm.size_bytes},
        Window{"memory.fc_tcdm alias", "memory.fc_tcdm.alias_base", "memory.fc_tcdm.size_bytes",
               m.fc_tcdm_alias_base, m.fc_tcdm.size_bytes},
        Window{"memory.l2", "memory.l2.base", "memory.l2.size_bytes", m.l2.base, m.l2.size_bytes},
        Window{"periph.stdout", "periph.stdout.base", "periph.stdout.size_bytes", io.stdout_.base,
               io.stdout_.size_bytes},
        Window{"periph.soc_ctrl", "periph.soc_ctrl.base", "periph.soc_ctrl.size_bytes", io.soc_ctrl.base,
               io.soc_ctrl.size_bytes},
        Window{"periph.gpio", "periph.gpio.base", "periph.gpio.size_bytes", io.gpio.base, io.gpio.size_bytes},
        Window{"periph.fc_timer", "periph.fc_timer.base", "periph.fc_timer.size_bytes", io.fc_timer.base,
               io.fc_timer.size_bytes},
        Window{"periph.fc_event_unit", "periph.fc_event_unit.base", "periph.fc_event_unit.size_bytes",
               io.fc_event_unit.base, io.fc_event_unit.size_bytes},
        Window{"periph.fc_demux_event_unit", "periph.fc_demux_event_unit.base",
               "periph.fc_demux_event_unit.size_bytes", io.fc_demux_event_unit.base,
               io.fc_demux_event_unit.size_bytes},
        Window{"cluster.tcdm", "cluster.tcdm.base", "cluster.tcdm.size_bytes", p.cluster.tcdm.base,
               p.cluster.tcdm.size_bytes},
        Window{"cluster.ctrl", "cluster.ctrl.base", "cluster.ctrl.size_bytes", p.cluster.ctrl.base,
               p.cluster.ctrl.size_bytes},
        Window{"cluster.event_unit", "cluster.event_unit.base", "cluster.event_unit.size_bytes",
               p.cluster.event_unit.base, p.cluster.event_unit.size_bytes},
        Window{"cluster.icache_ctrl", "cluster.icache_ctrl.base", "cluster.icache_ctrl.size_bytes",
               p.cluster.icache_ctrl.base, p.cluster.icache_ctrl.size_bytes},
        Window{"cluster.dma", "cluster.dma.base", "cluster.dma.size_bytes", p.cluster.dma.base,
               p.cluster.dma.size_bytes},
        Window{"cluster.demux_event_unit", "cluster.demux_event_unit.base",
               "cluster.demux_event_unit.size_bytes", p.cluster.demux_event_unit.base,
               p.cluster.demux_event_unit.size_bytes},
        Window{"cluster.demux_dma", "cluster.demux_dma.base", "cluster.demux_dma.size_bytes",
               p.cluster.demux_dma.base, p.cluster.demux_dma.size_bytes},
    };
    for (std::size_t i = 0; i < windows.size(); ++i) {
        const Window& a = windows[i];
        if (a.end() > (uint64_t{1} << 32))
            throw cfg.error(a.key(cfg),
                            fmt::format("{} {} ends beyond the 32-bit address space", a.name, a.range()));
        for (std::size_t j = 0; j < i; ++j) {
            const Window& b = windows[j];
            if (a.base < b.end() && b.base < a.end()) overlap(cfg, a, b);
        }
    }
}

} // namespace

Gap8Params load_params(const Config& cfg) {
    Gap8Params p;
    p.clocks = {.fc_mhz = cfg.get_double("clocks.fc_mhz"), .cl_mhz = cfg.get_double("clocks.cl_mhz")};
    p.memory = {.rom = region(cfg, "memory.rom"),
                .fc_tcdm = region(cfg, "memory.fc_tcdm"),
                .fc_tcdm_alias_base = u32(cfg, "memory.fc_tcdm.alias_base"),
                .l2 = region(cfg, "memory.l2")};
    p.periph = {.stdout_ = region(cfg, "periph.stdout"),
                .soc_ctrl = region(cfg, "periph.soc_ctrl"),
                .gpio = region(cfg, "periph.gpio"),
                .fc_timer = region(cfg, "periph.fc_timer"),
                .fc_event_unit = region(cfg, "periph.fc_event_unit"),
                .fc_demux_event_unit = region(cfg, "periph.fc_demux_event_unit")};
    p.cluster = cluster(cfg);
    p.fc = {.cluster_id = u32(cfg, "fc.cluster_id"),
            .core_id = u32(cfg, "fc.core_id"),
            .icache = icache(cfg, "fc.icache"),
            .timing = timing(cfg)};
    check_address_map(cfg, p);
    return p;
}

} // namespace gap8
