#pragma once
// Exact decimal text for raw × 10^exponent, so that CSV values round-trip bit for bit.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace gap8::trace {

/// raw × 10^exponent as a decimal without trailing zeros: (-593019865, -8) -> "-5.93019865".
std::string format_scaled(int64_t raw, int exponent);
/// Why a decimal did not parse, so that a reader can say which rule it broke.
enum class ScaledStatus { Ok, NotANumber, TooManyDecimals, OutOfRange };

struct ScaledValue {
    ScaledStatus status = ScaledStatus::NotANumber;
    int64_t value = 0; ///< n with text = n × 10^exponent, when status is Ok
};

/// The inverse of format_scaled: plain decimals only ([+-]digits[.digits], no exponent); OutOfRange when
/// n does not fit int64, TooManyDecimals when the text has nonzero digits below 10^exponent.
ScaledValue parse_scaled_value(std::string_view text, int exponent);
/// parse_scaled_value's value, or nullopt for any failure.
std::optional<int64_t> parse_scaled(std::string_view text, int exponent);

} // namespace gap8::trace
