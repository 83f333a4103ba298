#pragma once
// The power trace's sample rates: the RocketLogger's (rocketlogger.md §3), for --sample-rate and a run
// file's trace.sample_rate.
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace gap8::trace {

/// The RocketLogger's sample rates, Sps.
inline constexpr uint32_t kLoggerRates[] = {1, 10, 100, 1000, 2000, 4000, 8000, 16000, 32000, 64000};
inline constexpr uint32_t kDefaultSampleRate = 64000;

inline bool is_logger_rate(uint64_t rate_Sps) {
    return std::find(std::begin(kLoggerRates), std::end(kLoggerRates), rate_Sps) != std::end(kLoggerRates);
}

/// "1, 10, 100, ..., 64000": the rates, for a help text or an error.
inline std::string logger_rates_text() { return fmt::format("{}", fmt::join(kLoggerRates, ", ")); }

} // namespace gap8::trace
