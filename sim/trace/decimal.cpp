// Decimal-point shifting on the digit string; no floating point involved.
#include "sim/trace/decimal.h"

#include <cstdlib>

namespace gap8::trace {

std::string format_scaled(int64_t raw, int exponent) {
    bool negative = raw < 0;
    std::string digits = std::to_string(negative ? 0 - (uint64_t)raw : (uint64_t)raw);
    std::string out;
    if (exponent >= 0) {
        out = digits == "0" ? "0" : digits + std::string(exponent, '0');
    } else {
        size_t frac = (size_t)-exponent;
        if (digits.size() <= frac) digits.insert(0, frac - digits.size() + 1, '0');
        std::string int_part = digits.substr(0, digits.size() - frac);
        std::string frac_part = digits.substr(digits.size() - frac);
        while (!frac_part.empty() && frac_part.back() == '0')
            frac_part.pop_back();
        out = frac_part.empty() ? int_part : int_part + "." + frac_part;
    }
    return negative && out != "0" ? out.insert(0, 1, '-') : out;
}

ScaledValue parse_scaled_value(std::string_view text, int exponent) {
    bool negative = false;
    if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
        negative = text[0] == '-';
        text.remove_prefix(1);
    }
    if (text.empty()) return {ScaledStatus::NotANumber};
    std::string digits;
    int64_t frac = 0;
    bool dot = false, any_digit = false;
    for (char c : text) {
        if (c == '.' && !dot) {
            dot = true;
        } else if (c >= '0' && c <= '9') {
            // Leading zeros carry no value: dropping them keeps the digit string short.
            if (!(c == '0' && digits.empty() && !dot)) digits += c;
            frac += dot;
            any_digit = true;
        } else {
            return {ScaledStatus::NotANumber};
        }
    }
    if (!any_digit) return {ScaledStatus::NotANumber}; // "." or "-."
    if (digits.find_first_not_of('0') == std::string::npos) return {ScaledStatus::Ok, 0};
    // value = digits × 10^-frac = n × 10^exponent  =>  n = digits × 10^(-frac - exponent)
    int64_t shift = -frac - exponent;
    if (shift < 0) {
        // Only zeros may be cut: "1.50" at exponent -1 is 15, "1.55" is not representable.
        size_t cut = (size_t)-shift;
        if (cut > digits.size()) return {ScaledStatus::TooManyDecimals};
        for (size_t i = digits.size() - cut; i < digits.size(); ++i)
            if (digits[i] != '0') return {ScaledStatus::TooManyDecimals};
        digits.resize(digits.size() - cut);
    } else {
        // More than 19 significant digits overflow int64 whatever they are: no need to append zeros.
        size_t first = digits.find_first_not_of('0');
        if (digits.size() - first + (size_t)shift > 20) return {ScaledStatus::OutOfRange};
        digits += std::string((size_t)shift, '0');
    }
    unsigned __int128 v = 0; // empty digits (all cut) is 0
    for (char c : digits) {
        v = v * 10 + (unsigned)(c - '0');
        if (v > (unsigned __int128)INT64_MAX + 1) return {ScaledStatus::OutOfRange};
    }
    if (!negative && v > (unsigned __int128)INT64_MAX) return {ScaledStatus::OutOfRange};
    return {ScaledStatus::Ok, negative ? (int64_t)(0 - (uint64_t)v) : (int64_t)v};
}

std::optional<int64_t> parse_scaled(std::string_view text, int exponent) {
    ScaledValue v = parse_scaled_value(text, exponent);
    if (v.status != ScaledStatus::Ok) return std::nullopt;
    return v.value;
}

} // namespace gap8::trace
