#pragma once
// A configuration value and where it was set.
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

namespace gap8::config {

/// A leaf value; the alternative matches the Param's Type (UInt, Double, Bool, String).
using Value = std::variant<uint64_t, double, bool, std::string>;

/// One leaf assignment: schema entry `index` gets `value`, set at `source` (line 0 = no line).
struct Setting {
    std::size_t index = 0;
    Value value;
    std::string source;
    int line = 0;
};

} // namespace gap8::config
