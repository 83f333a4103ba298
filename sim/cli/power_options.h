#pragma once
// The power model's options of `gap8sim run`: --power FILE over the built-in configs/power/gap8.yaml,
// the -p power.KEY=VALUE overrides, --trace-dir and --sample-rate.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "sim/config/config.h"
#include "sim/trace/logger_rates.h"

namespace gap8::session {
struct PlatformSetting; // sim/session/run_config.h
} // namespace gap8::session

namespace gap8::cli {

using trace::kDefaultSampleRate;
using trace::kLoggerRates;

struct PowerOptions {
    std::optional<std::string> power_file; ///< --power FILE
    std::optional<std::string> trace_dir;  ///< --trace-dir DIR
    uint32_t sample_rate_Hz = kDefaultSampleRate;

    void add_to(boost::program_options::options_description& desc);
    /// Refuses a --sample-rate that is not a RocketLogger rate (boost::program_options::error).
    void check() const;
    /// The built-in power configuration, then a run file's `power:` keys, then --power, then the `power.`
    /// keys among `overrides` (-p).
    config::Config resolve(const std::vector<std::string>& overrides,
                           std::span<const session::PlatformSetting> run_file = {}) const;
};

/// True for a -p assignment of a power model key (`power.` ...), which the platform does not take.
bool is_power_override(const std::string& assignment);

} // namespace gap8::cli
