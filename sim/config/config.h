#pragma once
// Validated configuration: a YAML tree checked against a schema (every key known,
// typed and in range), with command-line overrides and a printable resolved form.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/config/value.h"

namespace gap8::config {

/// A configuration error; the message names the source (file or "-p") and the YAML path.
class ConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

enum class Type { UInt, Double, Bool, String };

/// One leaf of the schema: a dotted YAML path, its type, its range and what it means.
struct Param {
    std::string_view path; ///< e.g. "memory.l2.size_bytes"
    Type type;
    double min = 0; ///< inclusive range for UInt and Double
    double max = 0;
    std::string_view doc = {}; ///< one line: meaning, unit, source
    bool power_of_two = false; ///< UInt only: the value must be a power of two
};

/// A configuration that has been validated against a schema.
/// Values are copied in: a Config is a plain value, copies are independent.
class Config {
  public:
    /// Parses and validates YAML text that sets every key of the schema; `source` names it in
    /// errors (a file path, "<built-in ...>").
    static Config parse(std::string_view yaml_text, std::string source, std::span<const Param> schema);
    /// Reads and validates a YAML file that sets every key of the schema.
    static Config load_file(const std::string& path, std::span<const Param> schema);

    /// Sets the keys that YAML text sets (any subset), same validation as parse(); all or nothing.
    void overlay(std::string_view yaml_text, const std::string& source);
    /// Reads a YAML file with a subset of the keys and sets them over the current values.
    void overlay_file(const std::string& path);
    /// Applies "path=value" (from -p); the value is parsed as YAML scalar and validated. `source` names
    /// where it came from in errors and in origin() ("-p", or an option such as "--fc-mhz").
    void apply_override(std::string_view assignment, std::string_view source = "-p");

    /// Typed reads; a path outside the schema or of another type is a programming error
    /// (std::logic_error), since every schema key is present once the Config exists.
    uint64_t get_uint(std::string_view path) const;
    double get_double(std::string_view path) const;
    bool get_bool(std::string_view path) const;
    std::string get_string(std::string_view path) const;

    /// Where the current value of `path` was set: "configs/my.yaml:12" or "-p".
    std::string origin(std::string_view path) const;
    /// True when `path` still holds the value that parse() read (no overlay or -p changed it).
    bool from_base(std::string_view path) const;
    /// A ConfigError about `path` located where its value was set, for checks that span keys
    /// (e.g. `throw cfg.error("memory.l2.base", "overlaps memory.rom")`).
    ConfigError error(std::string_view path, std::string_view what) const;

    /// The fully resolved configuration as YAML, each leaf commented with its doc line.
    std::string dump_yaml() const;

    std::span<const Param> schema() const { return schema_; }
    const std::string& source() const { return source_; }

  private:
    Config(std::string source, std::span<const Param> schema);
    void set(const std::vector<Setting>& settings);
    const Setting& setting(std::string_view path, Type type) const;

    std::vector<Setting> values_; ///< one per schema entry, same order
    std::string source_;          ///< what parse() read the full configuration from
    std::span<const Param> schema_;
};

} // namespace gap8::config
