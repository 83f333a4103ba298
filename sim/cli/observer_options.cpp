#include "sim/cli/observer_options.h"

#include <fmt/format.h>

#include "sim/cli/build_info.h"

namespace gap8::cli {

namespace po = boost::program_options;

void ObserverOptions::add_to(po::options_description& desc) {
    desc.add_options() //
        ("profile", po::value(&profile)->value_name("FILE"),
         "write every core's cycles, instructions and stall cycles by cause per function (and, in run, per "
         "layer) to FILE, and the call stacks in the folded format (flame graphs, speedscope) to "
         "FILE.folded; "
         "columns in sim/profile/README.md") //
        ("vcd", po::value(&vcd)->value_name("FILE"),
         "write a VCD for GTKWave (timescale 1 ps): each core's state and pc, each DMA channel's busy and "
         "bytes, TCDM conflicts, barriers, the markers, each domain's power; signals in "
         "sim/timeline/README.md") //
        ("vcd-signals", po::value(&vcd_signals)->value_name("LIST"),
         ("the VCD's signal groups, comma-separated: all or any of " + timeline::vcd_group_names() +
          " (default: all)")
             .c_str()) //
        ("timeline", po::value(&timeline)->value_name("FILE.json"),
         "write a Trace Event timeline for Perfetto or chrome://tracing: a track per core (calls) and per "
         "DMA "
         "channel (transfers), L3 requests, layers and frames, each domain's power; tracks in "
         "sim/timeline/README.md");
}

session::ObserverRequest ObserverOptions::request() const {
    session::ObserverRequest r;
    r.profile = profile;
    r.vcd = vcd;
    r.timeline = timeline;
    r.version = version_line();
    if (vcd.empty() && vcd_signals != "all") throw po::error("--vcd-signals needs --vcd");
    try {
        r.vcd_groups = timeline::parse_vcd_groups(vcd_signals);
    } catch (const std::invalid_argument& e) {
        throw po::error(std::string("--vcd-signals: ") + e.what());
    }
    return r;
}

std::string top_functions_text(const std::vector<profile::TopFunction>& top) {
    uint64_t all = 0;
    for (const profile::TopFunction& f : top)
        all += f.cycles;
    std::string s = "---- profile: top functions (every core's cycles) ----\n";
    s += fmt::format("{:<36} {:>14} {:>14} {:>12} {:>12}\n", "function", "cycles", "instructions", "stalls",
                     "sleep");
    for (const profile::TopFunction& f : top)
        s += fmt::format("{:<36} {:>14} {:>14} {:>12} {:>12}\n", f.name, f.cycles, f.instructions,
                         f.stall_cycles, f.sleep_cycles);
    return s;
}

} // namespace gap8::cli
