#pragma once
// Validated configuration: a YAML tree checked against a schema (every key known,
// typed and in range), with command-line overrides and a printable resolved form.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

namespace gap8::config {

/// A configuration error; the message names the source (file or "-p") and the YAML path.
class ConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

enum class Type { UInt, Double, Bool, String };

/// One leaf of the schema: a dotted YAML path, its type, its range and what it means.
struct Param {
    std::string_view path;   ///< e.g. "memory.l2.size_bytes"
    Type type;
    double min = 0;          ///< inclusive range for UInt and Double
    double max = 0;
    std::string_view doc;    ///< one line: meaning, unit, source
};

/// A configuration that has been validated against a schema.
class Config {
  public:
    /// Parses and validates YAML text; `source` names it in errors (a file path, "<default>").
    static Config parse(std::string_view yaml_text, std::string source, std::span<const Param> schema);
    /// Reads and validates a YAML file.
    static Config load_file(const std::string& path, std::span<const Param> schema);

    /// Applies "path=value" (from -p); the value is parsed as YAML scalar and validated.
    void apply_override(std::string_view assignment);

    uint64_t get_uint(std::string_view path) const;
    double get_double(std::string_view path) const;
    bool get_bool(std::string_view path) const;
    std::string get_string(std::string_view path) const;

    /// The fully resolved configuration as YAML, each leaf commented with its doc line.
    std::string dump_yaml() const;

  private:
    YAML::Node root_;
    std::string source_;
    std::span<const Param> schema_;
};

} // namespace gap8::config
