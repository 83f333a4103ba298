#pragma once
// Numeric command-line options with a range, parsed by the project rather than by Boost: Boost's
// lexical_cast takes "-5" for an unsigned type and wraps it to 2^64-5, and it accepts "nan" and "inf" for a
// double. A value outside the range is a boost::program_options::error that names the option.
#include <cstdint>
#include <limits>
#include <string>

#include <boost/program_options.hpp>

namespace gap8::cli {

/// Parses `text` as a whole decimal integer in [min, max]; throws po::error naming `option` otherwise.
int64_t parse_integer_option(const std::string& option, const std::string& text, int64_t min, int64_t max);
/// The same for unsigned 64-bit values (no sign allowed).
uint64_t parse_unsigned_option(const std::string& option, const std::string& text, uint64_t min,
                               uint64_t max);
/// Parses `text` as a finite number; `min_exclusive` makes the lower bound strict (a frequency > 0).
double parse_real_option(const std::string& option, const std::string& text, double min, double max,
                         bool min_exclusive);

/// A value semantic for `--option N` that stores an integer in [min, max] into `*target` at po::notify.
template <class T>
boost::program_options::typed_value<std::string>* integer_option(T* target, const std::string& option, T min,
                                                                 T max = std::numeric_limits<T>::max()) {
    return boost::program_options::value<std::string>()->notifier([=](const std::string& text) {
        if constexpr (std::is_unsigned_v<T>)
            *target = static_cast<T>(parse_unsigned_option(option, text, min, max));
        else
            *target = static_cast<T>(parse_integer_option(option, text, min, max));
    });
}

/// A value semantic for `--option X` that stores a finite real number in the given range into `*target`.
boost::program_options::typed_value<std::string>* real_option(double* target, const std::string& option,
                                                              double min, double max, bool min_exclusive);

/// `real_option` for a quantity that must be > 0 (a frequency, a scale).
inline boost::program_options::typed_value<std::string>* positive_real_option(double* target,
                                                                              const std::string& option) {
    return real_option(target, option, 0.0, std::numeric_limits<double>::max(), true);
}

} // namespace gap8::cli
