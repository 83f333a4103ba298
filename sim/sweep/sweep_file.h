#pragma once
// A sweep file (examples/sweeps/*.yaml, sim/sweep/README.md): the keys of a run file, each either a fixed
// value or an axis under `axes:` (the points are their cartesian product), or an explicit `points:` list.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace gap8::sweep {

/// One value a point gives a parameter: the YAML nodes as written (they keep their lines for errors).
struct Assignment {
    std::string name; ///< the run file's key, "network.gamma", "cores", "platform.cluster.tcdm.banks"
    YAML::Node key;   ///< the key as written in the sweep file ("gamma")
    YAML::Node value; ///< a scalar
};

struct Axis {
    std::string name; ///< the run file's key
    YAML::Node key;
    std::vector<YAML::Node> values; ///< scalars, no two alike
};

struct SweepFile {
    std::string path;
    /// The fixed keys as a run file's tree (the short forms written in full): every point starts from it.
    YAML::Node fixed;
    std::vector<Axis> axes;                      ///< `axes:` in file order (empty with `points:`)
    std::vector<std::vector<Assignment>> points; ///< `points:` in file order (empty with `axes:`)
    /// The parameters that vary, in order: the axes' names, or every name a `points:` entry sets.
    std::vector<std::string> param_names;
};

/// The run file's key a sweep file's key stands for: the short forms `gamma`, `bypass`, `block` (and
/// `network` with a scalar value: the block), `fc_mhz`, `cl_mhz`, `vdd_v`, `fc_vdd_v`, `cl_vdd_v` are
/// network.* and clocks.*; any other name is returned as it is.
std::string canonical_name(const std::string& name, bool scalar_value);

/// Reads and checks a sweep file: a key that is both fixed and an axis, an axis that is not a non-empty
/// list of distinct scalars, `axes` with `points`, a `trace` key and any key a run file refuses are
/// config::ConfigErrors naming the file, the line and the YAML path.
SweepFile read_sweep_file(const std::string& path);

/// `base` (a map) with `value` set at the run file's key `name` (nested: network.gamma is network: {gamma:
/// ...}; platform.* and power.* take the rest of the name as one dotted key), as a new tree that shares the
/// other nodes with `base`. `key` is the sweep file's key node, for its line.
YAML::Node with_value(const YAML::Node& base, const std::string& name, const YAML::Node& key,
                      const YAML::Node& value);

} // namespace gap8::sweep
