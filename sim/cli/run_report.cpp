#include "sim/cli/run_report.h"

#include <algorithm>

#include <fmt/format.h>

#include "sim/isa/decoder.h"
#include "sim/isa/disasm.h"

namespace gap8::cli {

namespace {

constexpr const char* kClassNames[] = {"alu",  "mul", "mulh",    "div",    "load", "store", "branch", "jal",
                                       "jalr", "csr", "fence_i", "system", "mac",  "simd",  "hwloop", "elw"};
static_assert(std::size(kClassNames) == static_cast<size_t>(TimingClass::Count));

const char* end_name(RunResult::End e) {
    switch (e) {
    case RunResult::End::Exited: return "exited";
    case RunResult::End::Fault: return "fault";
    case RunResult::End::Limit: return "max_cycles";
    case RunResult::End::Deadlock: return "deadlock";
    case RunResult::End::Paused: return "paused";
    case RunResult::End::Breakpoint: return "breakpoint";
    }
    return "?";
}

std::string where(uint32_t pc, const loader::ElfImage& image) {
    std::string sym = image.describe(pc);
    return sym.empty() ? std::string() : " (" + sym + ")";
}

std::string insn_text(const Fault& f) {
    if (!f.insn_valid) return "(not fetchable)";
    Decoded d = decode(f.insn_bits);
    std::string bits = d.length == 2 ? fmt::format("0x{:04x}", d.bits) : fmt::format("0x{:08x}", d.bits);
    return bits + "  " + disassemble(d, f.pc);
}

/// A cluster core: cycles since it started, instructions, and where the other cycles went.
nlohmann::ordered_json cluster_core_report(Cluster& cl, uint32_t i) {
    using json = nlohmann::ordered_json;
    Ri5cyCore& core = cl.core(i);
    const Hart& h = core.hart();
    const CoreStats& s = h.stats;
    uint64_t tcdm_contention = 0, external = 0, other_memory = 0, event_unit = 0, port_wait = 0;
    json regions = json::array();
    for (const Region& reg : core.bus().regions()) {
        const AccessStats& a = reg.stats;
        if (a.loads + a.stores == 0) continue;
        const uint64_t stall = a.load_stall_cycles + a.store_stall_cycles;
        tcdm_contention += a.contention_cycles;
        port_wait += a.port_wait_cycles;
        if (reg.external)
            external += stall - a.port_wait_cycles;
        else if (reg.name.find("event_unit") != std::string::npos)
            event_unit += stall;
        else
            other_memory += stall - a.contention_cycles;
        regions.push_back({{"region", reg.name},
                           {"loads", a.loads},
                           {"stores", a.stores},
                           {"stall_cycles", stall},
                           {"contention_cycles", a.contention_cycles + a.port_wait_cycles}});
    }
    const bool started = cl.state(i) != Cluster::CoreState::Off || s.instructions() > 0;
    const uint64_t cycles = started ? h.cycles - cl.start_cycle(i) : 0;
    const uint64_t insns = s.instructions();
    json mix;
    for (size_t c = 0; c < std::size(kClassNames); ++c)
        mix[kClassNames[c]] = s.of_class(static_cast<TimingClass>(c));
    return {{"core", i},
            {"cycles", cycles},
            {"start_cycle", cl.start_cycle(i)},
            {"active_ps", cl.domain().time_of_cycle(cycles - s.sleep_cycles) - cl.domain().time_of_cycle(0)},
            {"instructions", insns},
            {"cpi", insns ? double(cycles) / double(insns) : 0.0},
            {"stall_cycles",
             {{"load_use", s.load_use_stall_cycles},
              {"branch_jump", s.branch_taken_stall_cycles + s.jump_stall_cycles +
                                  s.jalr_dependency_stall_cycles + s.unaligned_target_stall_cycles},
              {"mul_div", s.muldiv_stall_cycles},
              {"csr_system", s.csr_stall_cycles + s.trap_entry_cycles},
              {"tcdm_contention", tcdm_contention},
              {"icache_miss", s.icache_stall_cycles},
              {"external_memory", external},
              {"soc_port_wait", port_wait},
              {"other_memory", other_memory},
              {"event_unit", event_unit + s.elw_extra_cycles},
              {"sleep", s.sleep_cycles}}},
            {"icache_misses", s.icache_misses},
            {"instruction_mix", mix},
            {"memory", regions}};
}

nlohmann::ordered_json cluster_report(Cluster& cl) {
    using json = nlohmann::ordered_json;
    json cores = json::array();
    for (uint32_t i = 0; i < cl.cores(); ++i)
        cores.push_back(cluster_core_report(cl, i));
    json banks = json::array();
    for (uint32_t b = 0; b < cl.tcdm().banks(); ++b) {
        const Tcdm::BankStats& s = cl.tcdm().bank_stats(b);
        banks.push_back({{"bank", b},
                         {"accesses", s.accesses},
                         {"conflicts", s.conflicts},
                         {"conflict_cycles", s.conflict_cycles}});
    }
    const MchanStats& d = cl.dma().stats();
    return {{"frequency_hz", cl.domain().frequency_hz()},
            {"cores", cores},
            {"tcdm_banks", banks},
            {"icache", {{"hits", cl.icache().hits()}, {"misses", cl.icache().misses()}}},
            {"dma",
             {{"bytes_to_l1", d.bytes_ext_to_l1},
              {"bytes_from_l1", d.bytes_l1_to_ext},
              {"transfers", d.transfers_1d + d.transfers_2d},
              {"transfers_2d", d.transfers_2d},
              {"bursts", d.bursts},
              {"busy_cycles", d.busy_cycles},
              {"l1_conflict_cycles", d.l1_conflict_cycles}}}};
}

} // namespace

std::string fault_message(const Fault& f, const loader::ElfImage& image, const std::string& core) {
    std::string what = trap_cause_name(f.cause);
    std::string detail;
    switch (f.cause) {
    case TrapCause::LoadAccessFault:
    case TrapCause::StoreAccessFault:
    case TrapCause::InstructionAccessFault:
        detail = fmt::format("\n  address:     0x{:08x} is not mapped (or not accessible this way)", f.tval);
        break;
    case TrapCause::LoadMisaligned:
    case TrapCause::StoreMisaligned:
        detail = fmt::format("\n  address:     0x{:08x} (misaligned access to a peripheral)", f.tval);
        break;
    default: break;
    }
    return fmt::format(
        "{} stopped on an unhandled trap (no mtvec set): {} at pc 0x{:08x}{}\n  instruction: {}{}\n"
        "  mcause {}, mtval 0x{:08x}",
        core, what, f.pc, where(f.pc, image), insn_text(f), detail, static_cast<uint32_t>(f.cause), f.tval);
}

nlohmann::ordered_json run_report(Gap8Soc& soc, const RunResult& r, const loader::ElfImage& image) {
    using json = nlohmann::ordered_json;
    Hart& h = soc.fc().hart();
    const CoreStats& s = h.stats;
    json j;
    j["program"] = image.path;
    j["end"] = end_name(r.end);
    j["exit_code"] = r.end == RunResult::End::Exited ? json(r.exit_code) : json(nullptr);
    if (r.end == RunResult::End::Exited) j["exit_how"] = r.exit_how;
    uint64_t insns = s.instructions();
    uint64_t memory_stall = 0;
    json regions = json::array();
    for (const Region& reg : soc.fc_bus().regions()) {
        if (reg.stats.loads + reg.stats.stores == 0) continue;
        memory_stall += reg.stats.load_stall_cycles + reg.stats.store_stall_cycles;
        regions.push_back({{"region", reg.name},
                           {"loads", reg.stats.loads},
                           {"stores", reg.stats.stores},
                           {"load_stall_cycles", reg.stats.load_stall_cycles},
                           {"store_stall_cycles", reg.stats.store_stall_cycles},
                           {"misaligned", reg.stats.misaligned}});
    }
    json mix;
    for (size_t c = 0; c < std::size(kClassNames); ++c)
        mix[kClassNames[c]] = s.of_class(static_cast<TimingClass>(c));
    j["fc"] = {
        {"cycles", h.cycles},
        {"instructions", insns},
        {"cpi", insns ? double(h.cycles) / double(insns) : 0.0},
        {"compressed_instructions", s.compressed()},
        {"stall_cycles",
         {{"load_use", s.load_use_stall_cycles},
          {"branch_taken", s.branch_taken_stall_cycles},
          {"jump", s.jump_stall_cycles},
          {"jalr_dependency", s.jalr_dependency_stall_cycles},
          {"mul_div", s.muldiv_stall_cycles},
          {"csr_system", s.csr_stall_cycles},
          {"trap_entry", s.trap_entry_cycles},
          {"unaligned_target", s.unaligned_target_stall_cycles},
          {"icache_miss", s.icache_stall_cycles},
          {"memory", memory_stall},
          {"sleep", s.sleep_cycles}}},
        {"branches_taken", s.branches_taken},
        {"traps_taken", s.traps},
        {"icache", {{"hits", soc.fc().icache().hits()}, {"misses", soc.fc().icache().misses()}}},
        {"instruction_mix", mix},
        {"memory", regions},
        {"frequency_hz", soc.fc_domain().frequency_hz()},
    };
    j["fc"]["active_ps"] = soc.fc_domain().time_of_cycle(h.cycles - s.sleep_cycles);
    j["time_ps"] = r.time_ps;
    if (soc.cluster().ever_started()) {
        j["cluster"] = cluster_report(soc.cluster());
        j["cluster"]["time_ps"] = r.time_ps;
    }
    if (r.fault) {
        const Fault& f = *r.fault;
        j["fault"] = {{"cause", trap_cause_name(f.cause)},   {"mcause", static_cast<uint32_t>(f.cause)},
                      {"pc", fmt::format("0x{:08x}", f.pc)}, {"symbol", image.describe(f.pc)},
                      {"instruction", insn_text(f)},         {"tval", fmt::format("0x{:08x}", f.tval)}};
    }
    j["program_output"] = soc.stdout_device().output();
    return j;
}

namespace {

std::string cluster_report_text(const nlohmann::ordered_json& c) {
    std::string out =
        fmt::format("cluster          {:.1f} MHz; per core: cycles since start, instructions, stall cycles\n",
                    double(uint64_t(c["frequency_hz"])) / 1e6);
    out += "  core     cycles      insns  load-use  branch  mul/div  tcdm-cont  icache  ext-mem  soc-port  "
           "oth-mem  eu-wait     sleep\n";
    for (const auto& k : c["cores"]) {
        const auto& st = k["stall_cycles"];
        if (uint64_t(k["instructions"]) == 0) continue;
        out += fmt::format(
            "  cl{:<3}{:>10} {:>10} {:>9} {:>7} {:>8} {:>10} {:>7} {:>8} {:>9} {:>8} {:>8} {:>9}\n",
            uint64_t(k["core"]), uint64_t(k["cycles"]), uint64_t(k["instructions"]), uint64_t(st["load_use"]),
            uint64_t(st["branch_jump"]), uint64_t(st["mul_div"]) + uint64_t(st["csr_system"]),
            uint64_t(st["tcdm_contention"]), uint64_t(st["icache_miss"]), uint64_t(st["external_memory"]),
            uint64_t(st["soc_port_wait"]), uint64_t(st["other_memory"]), uint64_t(st["event_unit"]),
            uint64_t(st["sleep"]));
    }
    uint64_t acc = 0, conf = 0, conf_cycles = 0;
    std::string per_bank;
    for (const auto& b : c["tcdm_banks"]) {
        acc += uint64_t(b["accesses"]);
        conf += uint64_t(b["conflicts"]);
        conf_cycles += uint64_t(b["conflict_cycles"]);
        per_bank += fmt::format(" {}/{}", uint64_t(b["accesses"]), uint64_t(b["conflicts"]));
    }
    out += fmt::format(
        "  tcdm banks     {} accesses, {} conflicts ({} cycles); per bank accesses/conflicts:{}\n", acc, conf,
        conf_cycles, per_bank);
    out += fmt::format("  icache         {} hits, {} misses\n", uint64_t(c["icache"]["hits"]),
                       uint64_t(c["icache"]["misses"]));
    const auto& d = c["dma"];
    out += fmt::format("  dma            {} transfers ({} 2D), {} B to L1, {} B from L1, {} busy cycles\n",
                       uint64_t(d["transfers"]), uint64_t(d["transfers_2d"]), uint64_t(d["bytes_to_l1"]),
                       uint64_t(d["bytes_from_l1"]), uint64_t(d["busy_cycles"]));
    return out;
}

} // namespace

std::string run_report_text(const nlohmann::ordered_json& j) {
    const auto& fc = j["fc"];
    const auto& st = fc["stall_cycles"];
    std::string out = "---- gap8sim summary ----\n";
    std::string exit =
        j["exit_code"].is_null()
            ? fmt::format("none: the run ended on {}", std::string(j["end"]) == "fault" ? "an unhandled trap"
                                                       : std::string(j["end"]) == "deadlock" ? "a deadlock"
                                                                                             : "--max-cycles")
            : fmt::format("{} ({})", int(j["exit_code"]), std::string(j["exit_how"]));
    out += fmt::format("exit code        {}\n", exit);
    out += fmt::format("fc cycles        {}\n", uint64_t(fc["cycles"]));
    out += fmt::format("instructions     {} ({} compressed)\n", uint64_t(fc["instructions"]),
                       uint64_t(fc["compressed_instructions"]));
    out += fmt::format("CPI              {:.3f}\n", double(fc["cpi"]));
    out += "stall cycles     ";
    out += fmt::format(
        "load-use {}, taken branches {}, jumps {}, jalr dependency {}, mul/div {}, csr/system {}, "
        "trap entry {}, unaligned targets {}, icache misses {}, memory latency {}, asleep {}\n",
        uint64_t(st["load_use"]), uint64_t(st["branch_taken"]), uint64_t(st["jump"]),
        uint64_t(st["jalr_dependency"]), uint64_t(st["mul_div"]), uint64_t(st["csr_system"]),
        uint64_t(st["trap_entry"]), uint64_t(st["unaligned_target"]), uint64_t(st["icache_miss"]),
        uint64_t(st["memory"]), uint64_t(st["sleep"]));
    out += fmt::format("icache           {} hits, {} misses\n", uint64_t(fc["icache"]["hits"]),
                       uint64_t(fc["icache"]["misses"]));
    for (const auto& m : fc["memory"])
        out += fmt::format("memory {:<20}{} loads, {} stores, {} stall cycles, {} misaligned\n",
                           std::string(m["region"]), uint64_t(m["loads"]), uint64_t(m["stores"]),
                           uint64_t(m["load_stall_cycles"]) + uint64_t(m["store_stall_cycles"]),
                           uint64_t(m["misaligned"]));
    if (j.contains("cluster")) out += cluster_report_text(j["cluster"]);
    double time_us = double(uint64_t(j["time_ps"])) / 1e6;
    out += fmt::format("time             {:.3f} us at {:.1f} MHz ({} ps)\n", time_us,
                       double(uint64_t(fc["frequency_hz"])) / 1e6, uint64_t(j["time_ps"]));
    if (j.contains("cluster")) {
        uint64_t busiest = 0;
        for (const auto& k : j["cluster"]["cores"])
            busiest = std::max(busiest, uint64_t(k["active_ps"]));
        out += fmt::format(
            "active time      FC {} ps (not asleep), busiest cluster core {} ps at {:.1f} MHz\n",
            uint64_t(fc["active_ps"]), busiest, double(uint64_t(j["cluster"]["frequency_hz"])) / 1e6);
    }
    return out;
}

} // namespace gap8::cli
