#pragma once
// Exact decimal text for raw × 10^exponent, so that CSV values round-trip bit for bit.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace gap8::trace {

/// raw × 10^exponent as a decimal without trailing zeros: (-593019865, -8) -> "-5.93019865".
std::string format_scaled(int64_t raw, int exponent);
/// The inverse: the integer n with text = n × 10^exponent; nullopt when the text is not a number,
/// has more fractional digits than -exponent allows, or overflows.
std::optional<int64_t> parse_scaled(std::string_view text, int exponent);

} // namespace gap8::trace
