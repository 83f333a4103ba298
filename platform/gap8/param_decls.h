#pragma once
// Every key of the GAP8 configuration, declared once: its path, type, range, unit, meaning and
// source, and the field of Gap8Params it fills. The schema (gap8::schema()), the loader
// (gap8::load_params()) and the reference table of configs/README.md (keys_markdown()) are all
// derived from these declarations; the default values are configs/gap8.yaml's.
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "platform/gap8/params.h"
#include "sim/config/config.h"

namespace gap8 {

/// The field of Gap8Params that a key fills.
template <class T>
using Field = std::function<T&(Gap8Params&)>;

/// One configuration key.
struct ParamDecl {
    std::string path; ///< dotted YAML path, e.g. "memory.l2.size_bytes"
    config::Type type = config::Type::UInt;
    double min = 0; ///< inclusive range (UInt, Double)
    double max = 0;
    bool power_of_two = false;
    std::string unit;    ///< "cycles", "bytes", "address", "MHz", "bool", "-", ...
    std::string meaning; ///< what the value is: one short line (at most 80 characters, tested)
    std::string source;  ///< where it comes from: tags and sections of ../shared/specs/gap8.md ("" if none)
    std::string doc;     ///< the schema's doc line: "meaning; source"
    /// The base of an address window (its size is the group's size_bytes key): the loader checks
    /// that the windows fit in 32 bits and do not overlap.
    bool window_base = false;
    std::variant<Field<uint32_t>, Field<double>, Field<bool>> field;
};

/// Every key, in configs/gap8.yaml's order (the order print-config writes); built once.
const std::vector<ParamDecl>& param_decls();

/// The configs/README.md table of every key (key, unit, value, range, meaning, source), with the
/// values of `cfg` (the defaults when it is gap8::default_config()).
std::string keys_markdown(const config::Config& cfg);

} // namespace gap8
