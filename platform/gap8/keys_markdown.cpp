// keys_markdown: the reference table of configs/README.md, derived from the declarations.
#include <fmt/format.h>

#include "platform/gap8/param_decls.h"
#include "platform/gap8/schema.h"
#include "sim/config/scalar.h"

namespace gap8 {
namespace {

/// Table cells must not contain a bare '|'.
std::string cell(std::string_view text) {
    std::string out;
    for (char c : text)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out.empty() ? "-" : out;
}

config::Value value_of(const config::Config& cfg, const ParamDecl& d) {
    switch (d.type) {
    case config::Type::UInt: return cfg.get_uint(d.path);
    case config::Type::Double: return cfg.get_double(d.path);
    case config::Type::Bool: return cfg.get_bool(d.path);
    case config::Type::String: return cfg.get_string(d.path);
    }
    return {};
}

std::string range_of(const config::Param& p) {
    switch (p.type) {
    case config::Type::UInt:
        return fmt::format("{} .. {}{}", config::format_value(p, uint64_t(p.min)),
                           config::format_value(p, uint64_t(p.max)), p.power_of_two ? ", power of 2" : "");
    case config::Type::Double:
        return fmt::format("{} .. {}", config::format_value(p, p.min), config::format_value(p, p.max));
    case config::Type::Bool: return "true, false";
    case config::Type::String: return "text";
    }
    return {};
}

} // namespace

std::string keys_markdown(const config::Config& cfg) {
    std::string out = "| Key | Unit | Default | Range | Meaning | Source |\n|---|---|---|---|---|---|\n";
    const std::vector<ParamDecl>& decls = param_decls();
    const std::span<const config::Param> params = schema();
    for (std::size_t i = 0; i < decls.size(); ++i) {
        const ParamDecl& d = decls[i];
        out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", d.path, cell(d.unit),
                           config::format_value(params[i], value_of(cfg, d)), range_of(params[i]),
                           cell(d.meaning), cell(d.source));
    }
    return out;
}

} // namespace gap8
