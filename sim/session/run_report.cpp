#include "sim/session/run_report.h"

#include <algorithm>

#include <fmt/format.h>

#include "sim/isa/decoder.h"
#include "sim/isa/disasm.h"
#include "sim/session/run_end.h"

namespace gap8::session {

namespace {

using json = nlohmann::ordered_json;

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

/// The report is a walk over the activity registry, read at the time the run stopped.
struct Reader {
    const ActivityRegistry& reg;
    TimePs at;
    uint64_t operator()(const std::string& path) const { return reg.value(path, at); }
};

/// The memory windows `initiator` has, in the order its bus maps them (registration order).
std::vector<std::string> windows_of(const ActivityRegistry& reg, const std::string& initiator) {
    std::vector<std::string> names;
    const std::string tail = "/" + initiator + "/loads";
    for (const ActivityCounter& c : reg.counters()) {
        const std::string& p = c.path;
        if (p.rfind("mem/", 0) == 0 && p.size() > tail.size() + 4 &&
            p.compare(p.size() - tail.size(), tail.size(), tail) == 0)
            names.push_back(p.substr(4, p.size() - tail.size() - 4));
    }
    return names;
}

/// `prefix`/insn/TIMING/POWER/{rv32,rvc}: per timing class, all added (one pass over the registry).
json instruction_mix(const Reader& r, const std::string& prefix, uint64_t& total, uint64_t& compressed) {
    json mix = json::object();
    total = compressed = 0;
    const std::string head = prefix + "/insn/";
    for (const ActivityCounter& c : r.reg.counters()) {
        if (c.path.compare(0, head.size(), head) != 0) continue;
        const std::string cls = c.path.substr(head.size(), c.path.find('/', head.size()) - head.size());
        const uint64_t n = c.read(r.at);
        if (!mix.contains(cls)) mix[cls] = uint64_t{0};
        mix[cls] = uint64_t(mix[cls]) + n;
        total += n;
        if (c.path.ends_with("/rvc")) compressed += n;
    }
    return mix;
}

/// `core`/region/NAME as {NAME: cycles}, in the table's order; empty without a code-region table.
json code_regions(const Reader& r, const std::string& core) {
    json regions = json::object();
    if (!r.reg.find(core + "/region/other")) return regions; // no table: no walk over the registry
    for (const std::string& name : r.reg.children(core + "/region"))
        regions[name] = r(core + "/region/" + name);
    return regions;
}

/// A cluster core: cycles since it started, instructions, and where the other cycles went.
json cluster_core_report(const Reader& r, const ClockDomain& domain, uint32_t i) {
    const std::string core = fmt::format("cluster/core{}", i);
    const std::string stall = core + "/stall/";
    uint64_t tcdm_contention = 0, external = 0, other_memory = 0, event_unit = 0, port_wait = 0;
    json regions = json::array();
    for (const std::string& name : windows_of(r.reg, core)) {
        const std::string m = "mem/" + name + "/" + core + "/";
        const uint64_t loads = r(m + "loads"), stores = r(m + "stores");
        if (loads + stores == 0) continue;
        const uint64_t stall_cycles = r(m + "load_stall_cycles") + r(m + "store_stall_cycles");
        const uint64_t contention = r(m + "contention_cycles"), port = r(m + "port_wait_cycles");
        tcdm_contention += contention;
        port_wait += port;
        if (r(m + "external"))
            external += stall_cycles - port;
        else if (name.find("event_unit") != std::string::npos)
            event_unit += stall_cycles;
        else
            other_memory += stall_cycles - contention;
        regions.push_back({{"region", name},
                           {"loads", loads},
                           {"stores", stores},
                           {"stall_cycles", stall_cycles},
                           {"contention_cycles", contention + port}});
    }
    const uint64_t cycles = r(core + "/cycles"), sleep = r(core + "/state/asleep");
    uint64_t insns = 0, compressed = 0;
    json mix = instruction_mix(r, core, insns, compressed);
    json report = {{"core", i},
                   {"cycles", cycles},
                   {"start_cycle", r(core + "/start_cycle")},
                   {"active_ps", domain.time_of_cycle(cycles - sleep) - domain.time_of_cycle(0)},
                   {"instructions", insns},
                   {"cpi", insns ? double(cycles) / double(insns) : 0.0},
                   {"stall_cycles",
                    {{"load_use", r(stall + "load_use")},
                     {"branch_jump", r(stall + "branch_taken") + r(stall + "jump") +
                                         r(stall + "jalr_dependency") + r(stall + "unaligned_target")},
                     {"mul_div", r(stall + "mul_div")},
                     {"csr_system", r(stall + "csr_system") + r(stall + "trap_entry")},
                     {"tcdm_contention", tcdm_contention},
                     {"icache_miss", r(stall + "icache_miss")},
                     {"external_memory", external},
                     {"soc_port_wait", port_wait},
                     {"other_memory", other_memory},
                     {"event_unit", event_unit + r(stall + "elw_extra")},
                     {"sleep", sleep}}},
                   {"icache_misses", r(core + "/events/icache_misses")},
                   {"instruction_mix", mix},
                   {"memory", regions}};
    if (json code = code_regions(r, core); !code.empty()) report["code_regions"] = code;
    return report;
}

json cluster_report(const Reader& r, Cluster& cl) {
    json cores = json::array();
    for (uint32_t i = 0; i < cl.cores(); ++i)
        cores.push_back(cluster_core_report(r, cl.domain(), i));
    json banks = json::array();
    const std::vector<std::string> bank_names = r.reg.children("cluster/tcdm");
    for (uint32_t b = 0; b < bank_names.size(); ++b) {
        const std::string p = "cluster/tcdm/" + bank_names[b] + "/";
        banks.push_back({{"bank", b},
                         {"accesses", r(p + "accesses")},
                         {"conflicts", r(p + "conflicts")},
                         {"conflict_cycles", r(p + "conflict_cycles")}});
    }
    const std::string d = "cluster/dma/";
    return {{"frequency_hz", cl.domain().frequency_hz()},
            {"cores", cores},
            {"tcdm_banks", banks},
            {"icache", {{"hits", r("cluster/icache/hits")}, {"misses", r("cluster/icache/misses")}}},
            {"dma",
             {{"bytes_to_l1", r(d + "bytes_to_l1")},
              {"bytes_from_l1", r(d + "bytes_from_l1")},
              {"transfers", r(d + "transfers_1d") + r(d + "transfers_2d")},
              {"transfers_2d", r(d + "transfers_2d")},
              {"bursts", r(d + "bursts")},
              {"busy_cycles", r(d + "busy_cycles")},
              {"l1_conflict_cycles", r(d + "l1_conflict_cycles")}}}};
}

} // namespace

std::string fault_message(const Fault& f, const loader::ElfImage& image, const std::string& core) {
    if (f.is_device_fault())
        return fmt::format("{} stopped on a request the {} refused (a guest fault) at pc 0x{:08x}{}\n"
                           "  instruction: {}\n  reason:      {}",
                           core, f.device, f.pc, where(f.pc, image), insn_text(f), f.reason);
    std::string what = trap_cause_name(f.cause);
    std::string detail;
    switch (f.cause) {
    case TrapCause::LoadAccessFault:
    case TrapCause::StoreAccessFault:
    case TrapCause::InstructionAccessFault:
        detail = fmt::format("\n  address:     0x{:08x} {}", f.tval,
                             f.reason.empty() ? "is not mapped (or not accessible this way)" : f.reason);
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

nlohmann::ordered_json run_report(Gap8Soc& soc, const RunResult& res, const loader::ElfImage& image) {
    const Reader r{soc.activity(), res.time_ps};
    json j;
    j["program"] = image.path;
    j["end"] = end_name(res.end);
    j["exit_code"] = res.end == RunResult::End::Exited ? json(res.exit_code) : json(nullptr);
    if (res.end == RunResult::End::Exited) j["exit_how"] = res.exit_how;
    uint64_t memory_stall = 0;
    json regions = json::array();
    for (const std::string& name : windows_of(r.reg, "fc")) {
        const std::string m = "mem/" + name + "/fc/";
        const uint64_t loads = r(m + "loads"), stores = r(m + "stores");
        if (loads + stores == 0) continue;
        const uint64_t load_stall = r(m + "load_stall_cycles"), store_stall = r(m + "store_stall_cycles");
        memory_stall += load_stall + store_stall;
        regions.push_back({{"region", name},
                           {"loads", loads},
                           {"stores", stores},
                           {"load_stall_cycles", load_stall},
                           {"store_stall_cycles", store_stall},
                           {"misaligned", r(m + "misaligned")}});
    }
    uint64_t insns = 0, compressed = 0;
    json mix = instruction_mix(r, "fc", insns, compressed);
    const uint64_t cycles = r("fc/cycles"), sleep = r("fc/state/asleep");
    const std::string st = "fc/stall/";
    j["fc"] = {
        {"cycles", cycles},
        {"instructions", insns},
        {"cpi", insns ? double(cycles) / double(insns) : 0.0},
        {"compressed_instructions", compressed},
        {"stall_cycles",
         {{"load_use", r(st + "load_use")},
          {"branch_taken", r(st + "branch_taken")},
          {"jump", r(st + "jump")},
          {"jalr_dependency", r(st + "jalr_dependency")},
          {"mul_div", r(st + "mul_div")},
          {"csr_system", r(st + "csr_system")},
          {"trap_entry", r(st + "trap_entry")},
          {"unaligned_target", r(st + "unaligned_target")},
          {"icache_miss", r(st + "icache_miss")},
          {"memory", memory_stall},
          {"sleep", sleep}}},
        {"branches_taken", r("fc/events/branches_taken")},
        {"traps_taken", r("fc/events/traps")},
        {"icache", {{"hits", r("fc/icache/hits")}, {"misses", r("fc/icache/misses")}}},
        {"instruction_mix", mix},
        {"memory", regions},
        {"frequency_hz", soc.fc_domain().frequency_hz()},
    };
    j["fc"]["active_ps"] = soc.fc_domain().time_of_cycle(cycles - sleep);
    if (json code = code_regions(r, "fc"); !code.empty()) j["fc"]["code_regions"] = code;
    j["time_ps"] = res.time_ps;
    j["vdd_v"] = {{"fc", soc.params().clocks.fc_vdd_v}, {"cluster", soc.params().clocks.cl_vdd_v}};
    if (soc.cluster().ever_started()) {
        j["cluster"] = cluster_report(r, soc.cluster());
        j["cluster"]["time_ps"] = res.time_ps;
    }
    if (res.fault && res.fault->is_device_fault()) {
        const Fault& f = *res.fault;
        j["fault"] = {{"cause", f.device},
                      {"mcause", nullptr},
                      {"pc", fmt::format("0x{:08x}", f.pc)},
                      {"symbol", image.describe(f.pc)},
                      {"instruction", insn_text(f)},
                      {"tval", nullptr},
                      {"core", res.fault_core},
                      {"reason", f.reason}};
    } else if (res.fault) {
        const Fault& f = *res.fault;
        j["fault"] = {{"cause", trap_cause_name(f.cause)},   {"mcause", static_cast<uint32_t>(f.cause)},
                      {"pc", fmt::format("0x{:08x}", f.pc)}, {"symbol", image.describe(f.pc)},
                      {"instruction", insn_text(f)},         {"tval", fmt::format("0x{:08x}", f.tval)}};
        if (!f.reason.empty()) j["fault"]["reason"] = f.reason;
    }
    j["program_output"] = soc.stdout_device().output();
    return j;
}

namespace {

/// "other 120, im2col 4000, ..." from a code_regions object.
std::string code_regions_text(const nlohmann::ordered_json& regions) {
    std::string out;
    for (const auto& [name, cycles] : regions.items())
        out += fmt::format("{}{} {}", out.empty() ? "" : ", ", name, uint64_t(cycles));
    return out;
}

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
    for (const auto& k : c["cores"])
        if (k.contains("code_regions") && uint64_t(k["instructions"]) != 0)
            out += fmt::format("  cl{:<3}regions  {}\n", uint64_t(k["core"]),
                               code_regions_text(k["code_regions"]));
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
    std::string out = j.contains("gap8sim") ? fmt::format("---- gap8sim {} (commit {}) summary ----\n",
                                                          j["gap8sim"]["version"].get<std::string>(),
                                                          j["gap8sim"]["commit"].get<std::string>())
                                            : std::string("---- gap8sim summary ----\n");
    const std::string end = j["end"];
    std::string exit = "none: the run ended on --max-cycles";
    const bool device_fault = j.contains("fault") && j["fault"]["mcause"].is_null();
    if (end == "fault")
        exit = device_fault ? "none: the run ended on a request a device refused"
                            : "none: the run ended on an unhandled trap";
    if (end == "deadlock") exit = "none: the run ended on a deadlock";
    if (end == "interrupted") exit = "none: the run was interrupted";
    if (!j["exit_code"].is_null()) {
        const int64_t code = j["exit_code"];
        exit = fmt::format("{} ({})", code, std::string(j["exit_how"]));
        if (j.contains("status") && int64_t(j["status"]) != code)
            exit += fmt::format(", process status {} (the status carries only 0, 1 and 6..125)",
                                int(j["status"]));
    }
    out += fmt::format("end              {}\n", end);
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
    if (fc.contains("code_regions"))
        out += fmt::format("code regions     {}\n", code_regions_text(fc["code_regions"]));
    for (const auto& m : fc["memory"])
        out += fmt::format("memory {:<20}{} loads, {} stores, {} stall cycles, {} misaligned\n",
                           std::string(m["region"]), uint64_t(m["loads"]), uint64_t(m["stores"]),
                           uint64_t(m["load_stall_cycles"]) + uint64_t(m["store_stall_cycles"]),
                           uint64_t(m["misaligned"]));
    if (j.contains("cluster")) out += cluster_report_text(j["cluster"]);
    double time_us = double(uint64_t(j["time_ps"])) / 1e6;
    out += fmt::format("time             {:.3f} us at {:.1f} MHz ({} ps)\n", time_us,
                       double(uint64_t(fc["frequency_hz"])) / 1e6, uint64_t(j["time_ps"]));
    out += fmt::format("supply           FC {:.2f} V, cluster {:.2f} V\n", double(j["vdd_v"]["fc"]),
                       double(j["vdd_v"]["cluster"]));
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

} // namespace gap8::session
