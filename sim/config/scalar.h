#pragma once
// Reading a YAML scalar as a schema value, and writing a value back as YAML text.
#include <optional>
#include <string>
#include <string_view>

#include "sim/config/config.h"

namespace gap8::config {

/// A value, or the reason the text is not one (e.g. `expected an unsigned integer, got "four"`).
struct ScalarResult {
    std::optional<Value> value;
    std::string error;
};

/// Converts scalar text to the Param's type and checks its range. UInt accepts decimal and
/// 0x hex (not yaml-cpp's octal for a leading 0); Bool accepts true/false (any case); Double
/// accepts any finite decimal number.
ScalarResult convert_scalar(const Param& param, std::string_view text);

/// The value as YAML text: hex for address and size keys, so that dumps read like the spec.
std::string format_value(const Param& param, const Value& value);

/// What a value of `type` looks like, for messages: "an unsigned integer", "a number", ...
std::string_view expected_what(Type type);

/// Keys whose values read best in hex (named base, alias_base or size_bytes).
bool is_hex_key(std::string_view path);

} // namespace gap8::config
