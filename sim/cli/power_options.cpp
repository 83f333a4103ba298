#include "sim/cli/power_options.h"

#include <fmt/format.h>

#include "sim/cli/numeric_option.h"
#include "sim/power/power_config.h"
#include "sim/session/run_config.h"

namespace po = boost::program_options;

namespace gap8::cli {

bool is_power_override(const std::string& assignment) { return assignment.rfind("power.", 0) == 0; }

void PowerOptions::add_to(po::options_description& desc) {
    const std::string rates = trace::logger_rates_text();
    desc.add_options() //
        ("power", po::value<std::string>()->value_name("FILE")->notifier([this](const std::string& path) {
            power_file = path;
        }),
         "YAML file whose power.* keys override the built-in power model (configs/power/gap8.yaml); -p "
         "power.KEY=VALUE sets one") //
        ("trace-dir", po::value<std::string>()->value_name("DIR")->notifier([this](const std::string& dir) {
            trace_dir = dir;
        }),
         "write the power trace of the run to DIR: power.rld, power.csv (the logger's CSV), power_tidy.csv, "
         "power.svg and report.json (traces/README.md)") //
        ("sample-rate", integer_option<uint32_t>(&sample_rate_Hz, "sample-rate", 1, 64000)->value_name("SPS"),
         fmt::format("samples per second of the trace, a RocketLogger rate: {} (default {})", rates,
                     kDefaultSampleRate)
             .c_str());
}

void PowerOptions::check() const {
    if (trace::is_logger_rate(sample_rate_Hz)) return;
    const std::string rates = trace::logger_rates_text();
    throw po::error(
        fmt::format("--sample-rate: {} is not a RocketLogger rate ({} Sps)", sample_rate_Hz, rates));
}

config::Config PowerOptions::resolve(const std::vector<std::string>& overrides,
                                     std::span<const session::PlatformSetting> run_file) const {
    config::Config cfg = power::default_power_config();
    session::apply_platform(cfg, run_file);
    if (power_file) cfg.overlay_file(*power_file);
    for (const std::string& o : overrides)
        if (is_power_override(o)) cfg.apply_override(o);
    return cfg;
}

} // namespace gap8::cli
