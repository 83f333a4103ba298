#pragma once
// A strict reader of Value Change Dumps (IEEE 1364 §18) for the tests: it refuses what GTKWave would
// misread or a careless writer would produce (a missing timescale, unbalanced scopes, an identifier used
// before it is declared or declared twice, time that goes back or stands still, a value wider than its
// variable or of the wrong kind, a change before the first time), with the line. It keeps the changes of
// every variable, by its path ("gap8.cluster.cl0.state").
#include <cstdint>
#include <istream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gap8::test {

struct VcdVar {
    std::string path; ///< scopes and name, joined by '.'
    std::string type; ///< wire, reg, integer, real
    uint32_t width = 1;
    std::string id;
};

struct VcdChange {
    uint64_t time = 0;
    std::string value; ///< bits ("1011", "x") or a real's text
};

struct VcdDump {
    std::string timescale; ///< "1ps"
    std::vector<VcdVar> vars;
    std::vector<std::string> scopes;                       ///< every scope's path, in order
    std::map<std::string, std::vector<VcdChange>> changes; ///< by path, $dumpvars's initial value first
    uint64_t last_time = 0;
    uint64_t value_changes = 0;

    const VcdVar* var(const std::string& path) const;
    /// The changes of `path` (std::out_of_range if no such variable).
    const std::vector<VcdChange>& of(const std::string& path) const;
};

/// A VCD that breaks a rule: "line 12: ...".
class VcdError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

VcdDump read_vcd_strict(std::istream& in);

/// A value's bits as a number (a real's value truncated; x or z: std::invalid_argument).
uint64_t vcd_number(const std::string& value);

} // namespace gap8::test
