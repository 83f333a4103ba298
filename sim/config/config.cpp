#include "sim/config/config.h"

#include <fmt/format.h>

#include "sim/config/located_error.h"
#include "sim/config/schema_lookup.h"
#include "sim/config/yaml_reader.h"

namespace gap8::config {
namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::string_view type_name(Type type) {
    switch (type) {
    case Type::UInt: return "UInt";
    case Type::Double: return "Double";
    case Type::Bool: return "Bool";
    case Type::String: return "String";
    }
    return "?";
}

} // namespace

Config::Config(std::string source, std::span<const Param> schema)
    : values_(schema.size()), source_(std::move(source)), schema_(schema) {}

Config Config::parse(std::string_view yaml_text, std::string source, std::span<const Param> schema) {
    check_schema(schema);
    Config cfg(std::move(source), schema);
    const std::vector<Setting> settings =
        read_settings(load_yaml(yaml_text, cfg.source_), cfg.source_, schema);
    std::vector<bool> present(schema.size(), false);
    for (const Setting& s : settings)
        present[s.index] = true;
    std::vector<std::string_view> missing;
    for (std::size_t i = 0; i < schema.size(); ++i)
        if (!present[i]) missing.push_back(schema[i].path);
    if (!missing.empty()) {
        std::string what = "missing key";
        if (missing.size() > 1)
            what += fmt::format(" (and {} more: {})", missing.size() - 1,
                                fmt::join(missing.begin() + 1,
                                          missing.begin() + std::min<std::size_t>(missing.size(), 6), ", "));
        if (missing.size() > 6) what.insert(what.size() - 1, ", ...");
        throw located_error(cfg.source_, 0, missing.front(), what);
    }
    cfg.set(settings);
    return cfg;
}

Config Config::load_file(const std::string& path, std::span<const Param> schema) {
    return parse(read_text_file(path), path, schema);
}

void Config::overlay(std::string_view yaml_text, const std::string& source) {
    set(read_settings(load_yaml(yaml_text, source), source, schema_));
}

void Config::overlay_file(const std::string& path) { overlay(read_text_file(path), path); }

void Config::apply_override(std::string_view assignment, std::string_view source_name) {
    const std::string source(source_name);
    const auto eq = assignment.find('=');
    const std::string path(trim(assignment.substr(0, eq)));
    if (eq == std::string_view::npos || path.empty())
        throw ConfigError(fmt::format("{} {}: expected path=value, e.g. fc.timing.mulh_cycles=6", source,
                                      printable(assignment)));
    const auto index = find_leaf(schema_, path);
    if (!index && is_group(schema_, path))
        throw located_error(
            source, 0, path,
            fmt::format("is a group of keys ({}), not a value", fmt::join(child_names(schema_, path), ", ")));
    if (!index) throw located_error(source, 0, path, "unknown key" + suggestion(schema_, path));
    const std::string text(trim(assignment.substr(eq + 1)));
    // The value is YAML like a file's (one document, nesting bounded): the same parser.
    const YamlResult value = parse_yaml(text);
    if (!value.error.empty())
        throw located_error(source, 0, path,
                            fmt::format("cannot parse value \"{}\": {}", printable(text), value.error));
    set({read_leaf(value.root, schema_, *index, source, 0)});
}

void Config::set(const std::vector<Setting>& settings) {
    for (const Setting& s : settings)
        values_[s.index] = s;
}

const Setting& Config::setting(std::string_view path, Type type) const {
    const auto index = find_leaf(schema_, path);
    if (!index) throw std::logic_error(fmt::format("config: {} is not a key of the schema", path));
    if (schema_[*index].type != type)
        throw std::logic_error(fmt::format("config: {} is a {} key, read as {}", path,
                                           type_name(schema_[*index].type), type_name(type)));
    return values_[*index];
}

uint64_t Config::get_uint(std::string_view path) const {
    return std::get<uint64_t>(setting(path, Type::UInt).value);
}
double Config::get_double(std::string_view path) const {
    return std::get<double>(setting(path, Type::Double).value);
}
bool Config::get_bool(std::string_view path) const { return std::get<bool>(setting(path, Type::Bool).value); }
std::string Config::get_string(std::string_view path) const {
    return std::get<std::string>(setting(path, Type::String).value);
}

std::string Config::origin(std::string_view path) const {
    const auto index = find_leaf(schema_, path);
    if (!index) throw std::logic_error(fmt::format("config: {} is not a key of the schema", path));
    return location(values_[*index].source, values_[*index].line);
}

bool Config::from_base(std::string_view path) const {
    const auto index = find_leaf(schema_, path);
    if (!index) throw std::logic_error(fmt::format("config: {} is not a key of the schema", path));
    return values_[*index].source == source_;
}

ConfigError Config::error(std::string_view path, std::string_view what) const {
    const auto index = find_leaf(schema_, path);
    if (!index) throw std::logic_error(fmt::format("config: {} is not a key of the schema", path));
    return located_error(values_[*index].source, values_[*index].line, path, what);
}

} // namespace gap8::config
