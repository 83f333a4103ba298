#include "sim/cli/numeric_option.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& text, const std::string& wanted) {
    throw po::error(fmt::format("--{}: '{}' is not {}", option, text, wanted));
}

std::string integer_range(int64_t min, int64_t max) {
    if (max == std::numeric_limits<int64_t>::max()) return fmt::format("a whole number >= {}", min);
    return fmt::format("a whole number from {} to {}", min, max);
}

std::string unsigned_range(uint64_t min, uint64_t max) {
    if (max == std::numeric_limits<uint64_t>::max()) return fmt::format("a whole number >= {}", min);
    return fmt::format("a whole number from {} to {}", min, max);
}

template <class T>
bool parse_whole(const std::string& text, T& value) {
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && !text.empty();
}

} // namespace

int64_t parse_integer_option(const std::string& option, const std::string& text, int64_t min, int64_t max) {
    int64_t v = 0;
    if (!parse_whole(text, v) || v < min || v > max) refuse(option, text, integer_range(min, max));
    return v;
}

uint64_t parse_unsigned_option(const std::string& option, const std::string& text, uint64_t min,
                               uint64_t max) {
    uint64_t v = 0;
    if (!parse_whole(text, v) || v < min || v > max) refuse(option, text, unsigned_range(min, max));
    return v;
}

double parse_real_option(const std::string& option, const std::string& text, double min, double max,
                         bool min_exclusive) {
    double v = 0;
    if (!parse_whole(text, v) || !std::isfinite(v) || (min_exclusive ? !(v > min) : v < min) || v > max) {
        std::string wanted =
            min_exclusive ? fmt::format("a number > {}", min) : fmt::format("a number >= {}", min);
        if (max != std::numeric_limits<double>::max()) wanted += fmt::format(" and <= {}", max);
        refuse(option, text, wanted);
    }
    return v;
}

po::typed_value<std::string>* real_option(double* target, const std::string& option, double min, double max,
                                          bool min_exclusive) {
    return po::value<std::string>()->notifier(
        [=](const std::string& text) { *target = parse_real_option(option, text, min, max, min_exclusive); });
}

} // namespace gap8::cli
