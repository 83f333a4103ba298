#include "sim/config/scalar.h"

#include <bit>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "sim/config/located_error.h"

namespace gap8::config {
namespace {

ScalarResult fail(std::string error) { return {std::nullopt, std::move(error)}; }

std::string got(Type type, std::string_view text) {
    return fmt::format("expected {}, got \"{}\"", expected_what(type), printable(text));
}

std::string format_uint(std::string_view path, uint64_t v) {
    return is_hex_key(path) ? fmt::format("0x{:X}", v) : fmt::format("{}", v);
}

std::string format_double(double v) {
    std::string s = fmt::format("{}", v);
    // Keep a visible fraction so that the dump shows the key is a number, not a count.
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

ScalarResult convert_uint(const Param& p, std::string_view text) {
    const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
    const std::string_view digits = hex ? text.substr(2) : text;
    uint64_t v = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v, hex ? 16 : 10);
    if (ec == std::errc::result_out_of_range)
        return fail(fmt::format("\"{}\" is too large", printable(text)));
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
        return fail(got(p.type, text));
    const auto d = static_cast<double>(v);
    if (d < p.min || d > p.max)
        return fail(fmt::format("{} is out of range [{}, {}]", format_uint(p.path, v),
                                format_uint(p.path, static_cast<uint64_t>(p.min)),
                                format_uint(p.path, static_cast<uint64_t>(p.max))));
    if (p.power_of_two && !std::has_single_bit(v))
        return fail(fmt::format("{} is not a power of two", format_uint(p.path, v)));
    return {Value(v), {}};
}

ScalarResult convert_double(const Param& p, std::string_view text) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        return fail(got(p.type, text));
    if (v < p.min || v > p.max) return fail(fmt::format("{} is out of range [{}, {}]", v, p.min, p.max));
    return {Value(v), {}};
}

ScalarResult convert_bool(const Param& p, std::string_view text) {
    // YAML 1.2 core schema booleans; "yes"/"on" are YAML 1.1 and too easy to mistype.
    if (text == "true" || text == "True" || text == "TRUE") return {Value(true), {}};
    if (text == "false" || text == "False" || text == "FALSE") return {Value(false), {}};
    return fail(got(p.type, text));
}

} // namespace

std::string_view expected_what(Type type) {
    switch (type) {
    case Type::UInt: return "an unsigned integer";
    case Type::Double: return "a number";
    case Type::Bool: return "true or false";
    case Type::String: return "a string";
    }
    return "a value";
}

bool is_hex_key(std::string_view path) {
    const std::string_view leaf = path.substr(path.rfind('.') + 1);
    return leaf == "base" || leaf == "alias_base" || leaf == "size_bytes";
}

ScalarResult convert_scalar(const Param& param, std::string_view text) {
    switch (param.type) {
    case Type::UInt: return convert_uint(param, text);
    case Type::Double: return convert_double(param, text);
    case Type::Bool: return convert_bool(param, text);
    case Type::String: return {Value(std::string(text)), {}};
    }
    return fail("unknown parameter type");
}

std::string format_value(const Param& param, const Value& value) {
    switch (param.type) {
    case Type::UInt: return format_uint(param.path, std::get<uint64_t>(value));
    case Type::Double: return format_double(std::get<double>(value));
    case Type::Bool: return std::get<bool>(value) ? "true" : "false";
    case Type::String: {
        // Double-quoted YAML, so that any text (": ", "#", leading spaces) reads back unchanged.
        std::string out = "\"";
        for (const char c : std::get<std::string>(value)) {
            if (c == '"' || c == '\\') out += '\\';
            if (c == '\n') {
                out += "\\n";
                continue;
            }
            out += c;
        }
        return out + "\"";
    }
    }
    return {};
}

} // namespace gap8::config
