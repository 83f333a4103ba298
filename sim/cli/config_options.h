#pragma once
// The configuration options every command shares: --opp, --config, -p, --fc-mhz, --cl-mhz, --vdd,
// --fc-vdd, --cl-vdd, --print-config.
//
// Precedence, lowest first: the built-in configs/gap8.yaml; the operating point (--opp, else a run file's
// `opp:`); a run file's platform and clock keys; --config; -p; then --fc-mhz, --cl-mhz, --vdd, and
// --fc-vdd/--cl-vdd over --vdd. An explicit option always wins.
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "sim/config/config.h"

namespace gap8::cli {

struct ConfigOptions {
    std::optional<std::string> opp;         ///< --opp NAME or FILE.yaml, if given
    std::optional<std::string> config_file; ///< --config, if given
    std::vector<std::string> overrides;
    double fc_mhz = 0; ///< 0: as configured (the options take only values > 0)
    double cl_mhz = 0;
    double vdd_v = 0; ///< 0: as configured (the options take only the DC/DC range)
    double fc_vdd_v = 0;
    double cl_vdd_v = 0;
    bool print_config = false;
    /// The command takes the power model's keys: -p power.* is left to PowerOptions, not the platform.
    bool power_keys = false;
    /// add_to() offers --print-config (a command that only runs, such as regress check, leaves it out).
    bool offer_print_config = true;

    /// Adds the options to `desc`, bound to this object's fields.
    void add_to(boost::program_options::options_description& desc);
    /// The built-in configuration with the operating point (--opp, else `run_file_opp`) applied.
    config::Config preset_base(const std::optional<std::string>& run_file_opp = std::nullopt) const;
    /// preset_base() with the file, the -p overrides and the frequency and voltage options applied.
    config::Config resolve() const;
    /// The same over `base` (e.g. preset_base() with a run file's platform keys set). Prints a warning on
    /// stderr for a clock above the datasheet limit at its voltage (platform/gap8/operating_point.h).
    config::Config resolve(config::Config base) const;
};

} // namespace gap8::cli
