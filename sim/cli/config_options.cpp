#include "sim/cli/config_options.h"

#include <iostream>

#include <fmt/format.h>

#include "platform/gap8/default_config.h"
#include "platform/gap8/operating_point.h"
#include "platform/gap8/opp_presets.h"
#include "sim/cli/diagnostics.h"
#include "sim/cli/numeric_option.h"
#include "sim/cli/power_options.h"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

po::typed_value<std::string>* vdd_option(double* target, const char* name) {
    return real_option(target, name, k_min_vdd_v, k_max_vdd_v, false);
}

} // namespace

void ConfigOptions::add_to(po::options_description& desc) {
    desc.add_options() //
        ("opp", po::value<std::string>()->value_name("NAME")->notifier([this](const std::string& name) {
            opp = name;
        }),
         "operating point applied first: energy-efficient (FC 50, cluster 100 MHz, 1.0 V), max-performance "
         "(250, 175 MHz, 1.2 V) or a YAML file (configs/opp/)") //
        ("config", po::value<std::string>()->value_name("FILE")->notifier([this](const std::string& path) {
            config_file = path;
        }),
         "YAML file whose keys override the built-in GAP8 description (configs/gap8.yaml)") //
        ("param,p", po::value(&overrides)->composing()->value_name("PATH=VALUE"),
         "override one key, e.g. -p fc.timing.mulh_cycles=5 (repeatable; applied after --config)") //
        ("fc-mhz", positive_real_option(&fc_mhz, "fc-mhz")->value_name("MHZ"),
         "FC/SoC clock frequency (= -p clocks.fc_mhz=MHZ)") //
        ("cl-mhz", positive_real_option(&cl_mhz, "cl-mhz")->value_name("MHZ"),
         "cluster clock frequency (= -p clocks.cl_mhz=MHZ)") //
        ("vdd", vdd_option(&vdd_v, "vdd")->value_name("V"),
         "supply of both domains, 0.8 to 1.2 V (= -p clocks.fc_vdd_v=V -p clocks.cl_vdd_v=V)") //
        ("fc-vdd", vdd_option(&fc_vdd_v, "fc-vdd")->value_name("V"),
         "FC/SoC supply, V (= -p clocks.fc_vdd_v=V; over --vdd)") //
        ("cl-vdd", vdd_option(&cl_vdd_v, "cl-vdd")->value_name("V"),
         "cluster supply, V (= -p clocks.cl_vdd_v=V; over --vdd)");
    if (offer_print_config)
        desc.add_options()("print-config", po::bool_switch(&print_config),
                           "print the fully resolved configuration as YAML and exit");
}

config::Config ConfigOptions::preset_base(const std::optional<std::string>& run_file_opp) const {
    config::Config cfg = default_config();
    if (opp)
        apply_opp(cfg, *opp, "--opp");
    else if (run_file_opp)
        apply_opp(cfg, *run_file_opp, "opp");
    return cfg;
}

config::Config ConfigOptions::resolve() const { return resolve(preset_base()); }

config::Config ConfigOptions::resolve(config::Config cfg) const {
    if (config_file) cfg.overlay_file(*config_file); // an empty name is an error too, not "no file"
    for (const std::string& o : overrides)
        if (!power_keys || !is_power_override(o)) cfg.apply_override(o);
    if (fc_mhz != 0) cfg.apply_override(fmt::format("clocks.fc_mhz={}", fc_mhz), "--fc-mhz");
    if (cl_mhz != 0) cfg.apply_override(fmt::format("clocks.cl_mhz={}", cl_mhz), "--cl-mhz");
    if (vdd_v != 0) {
        cfg.apply_override(fmt::format("clocks.fc_vdd_v={}", vdd_v), "--vdd");
        cfg.apply_override(fmt::format("clocks.cl_vdd_v={}", vdd_v), "--vdd");
    }
    if (fc_vdd_v != 0) cfg.apply_override(fmt::format("clocks.fc_vdd_v={}", fc_vdd_v), "--fc-vdd");
    if (cl_vdd_v != 0) cfg.apply_override(fmt::format("clocks.cl_vdd_v={}", cl_vdd_v), "--cl-vdd");
    const ClockParams clocks{.fc_mhz = cfg.get_double("clocks.fc_mhz"),
                             .cl_mhz = cfg.get_double("clocks.cl_mhz"),
                             .fc_vdd_v = cfg.get_double("clocks.fc_vdd_v"),
                             .cl_vdd_v = cfg.get_double("clocks.cl_vdd_v")};
    for (const std::string& w : operating_point_warnings(clocks))
        warn(w);
    return cfg;
}

} // namespace gap8::cli
