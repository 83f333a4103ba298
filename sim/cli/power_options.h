#pragma once
// The power model's options of `gap8sim run`: --power FILE over the built-in configs/power/gap8.yaml,
// the -p power.KEY=VALUE overrides, --trace-dir and --sample-rate.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "sim/config/config.h"
#include "sim/tracing/marker_resolution.h"

namespace gap8::cli {

/// The RocketLogger's sample rates (rocketlogger.md §3), Sps: one list, sim/tracing's.
inline constexpr const auto& kLoggerRates = trace::kLoggerRates_Sps;
inline constexpr uint32_t kDefaultSampleRate = 64000;

struct PowerOptions {
    std::optional<std::string> power_file; ///< --power FILE
    std::optional<std::string> trace_dir;  ///< --trace-dir DIR
    uint32_t sample_rate_Hz = kDefaultSampleRate;

    void add_to(boost::program_options::options_description& desc);
    /// Refuses a --sample-rate that is not a RocketLogger rate (boost::program_options::error).
    void check() const;
    /// The built-in power configuration, then --power, then the `power.` keys among `overrides` (-p).
    config::Config resolve(const std::vector<std::string>& overrides) const;
};

/// True for a -p assignment of a power model key (`power.` ...), which the platform does not take.
bool is_power_override(const std::string& assignment);

} // namespace gap8::cli
