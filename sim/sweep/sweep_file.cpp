#include "sim/sweep/sweep_file.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "sim/config/closest_name.h"
#include "sim/config/located_error.h"
#include "sim/config/yaml_reader.h"
#include "sim/session/run_config.h"

namespace gap8::sweep {

namespace {

using config::located_error;

int line_of(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }

/// The short forms a sweep file may write at its top level and as axis names.
struct ShortForm {
    const char* name;
    const char* run_key;
};
constexpr ShortForm kShortForms[] = {
    {"gamma", "network.gamma"},      {"bypass", "network.bypass"},    {"block", "network.block"},
    {"fc_mhz", "clocks.fc_mhz"},     {"cl_mhz", "clocks.cl_mhz"},     {"vdd_v", "clocks.vdd_v"},
    {"fc_vdd_v", "clocks.fc_vdd_v"}, {"cl_vdd_v", "clocks.cl_vdd_v"},
};

/// The components of a run file's key: network.gamma -> {network, gamma}; platform.a.b -> {platform, a.b}.
std::vector<std::string> components(const std::string& name) {
    for (const char* root : {"platform.", "power."})
        if (name.rfind(root, 0) == 0) {
            const size_t dot = std::string(root).size() - 1;
            return {name.substr(0, dot), name.substr(dot + 1)};
        }
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1)
        out.push_back(name.substr(start, dot - start));
    out.push_back(name.substr(start));
    return out;
}

/// A scalar node that reads as written on `line` (1-based), for the errors of the run file's reader.
YAML::Node scalar_at(const std::string& text, int line) {
    YAML::Emitter quoted;
    quoted << YAML::DoubleQuoted << text;
    return YAML::Load(std::string(static_cast<size_t>(std::max(line, 1) - 1), '\n') + quoted.c_str());
}

YAML::Node set_path(const YAML::Node& base, const std::vector<std::string>& comps, size_t i, int line,
                    const YAML::Node& value) {
    YAML::Node out(YAML::NodeType::Map);
    bool found = false;
    if (base.IsMap())
        for (const auto& entry : base) {
            if (!found && i + 1 < comps.size() && entry.first.IsScalar() &&
                entry.first.Scalar() == comps[i] && entry.second.IsMap()) {
                out.force_insert(entry.first, set_path(entry.second, comps, i + 1, line, value));
                found = true;
            } else {
                out.force_insert(entry.first, entry.second);
            }
        }
    if (!found)
        out.force_insert(scalar_at(comps[i], line),
                         i + 1 == comps.size()
                             ? value
                             : set_path(YAML::Node(YAML::NodeType::Map), comps, i + 1, line, value));
    return out;
}

/// The line of the key `name` in `tree` (a run file's tree), 0 if it is not set there.
int find_line(const YAML::Node& tree, const std::string& name) {
    const std::vector<std::string> comps = components(name);
    YAML::Node at;
    at.reset(tree);
    for (size_t i = 0; i < comps.size(); ++i) {
        if (!at.IsMap()) return 0;
        bool found = false;
        for (const auto& entry : at)
            if (entry.first.IsScalar() && entry.first.Scalar() == comps[i]) {
                if (i + 1 == comps.size()) return std::max(line_of(entry.first), 1);
                at.reset(entry.second);
                found = true;
                break;
            }
        if (!found) return 0;
    }
    return 0;
}

/// Refuses a key that is neither a run file's (network.gamma, cores, platform.*, power.*) nor a short form,
/// with the nearest of them.
void check_known(const std::string& file, const YAML::Node& key, const std::string& where,
                 const std::string& name) {
    if (name == "platform" || name == "power" || name.rfind("platform.", 0) == 0 ||
        name.rfind("power.", 0) == 0)
        return;
    std::vector<std::string> known = {"platform", "power"};
    for (const config::Param& p : session::run_schema()) {
        known.emplace_back(p.path);
        if (const size_t dot = p.path.find('.'); dot != std::string_view::npos)
            known.emplace_back(p.path.substr(0, dot));
        if (name == p.path || std::string(p.path).rfind(name + ".", 0) == 0) return; // a key or a group
    }
    for (const ShortForm& f : kShortForms)
        known.emplace_back(f.name);
    const std::string near = config::closest_name(name, known);
    throw located_error(file, std::max(line_of(key), 1), where,
                        "unknown key" + (near.empty() ? std::string(" (sim/sweep/README.md lists the keys)")
                                                      : fmt::format(" (did you mean {}?)", near)));
}

class SweepReader {
  public:
    explicit SweepReader(const std::string& path) : path_(path) {}

    SweepFile read() {
        SweepFile s;
        s.path = path_;
        s.fixed.reset(YAML::Node(YAML::NodeType::Map));
        const YAML::Node root = config::load_yaml(config::read_text_file(path_), path_);
        if (root.IsNull()) return s;
        if (!root.IsMap())
            throw located_error(path_, line_of(root), "",
                                "expected a map: a run file's keys, axes: or points:");
        YAML::Node axes, points;
        int axes_line = 0;
        bool has_points = false;
        for (const auto& entry : root) {
            const int line = line_of(entry.first);
            if (!entry.first.IsScalar()) throw located_error(path_, line, "", "a key must be a name");
            const std::string& name = entry.first.Scalar();
            if (name == "axes") {
                axes.reset(entry.second);
                axes_line = line;
            } else if (name == "points") {
                if (axes_line)
                    throw located_error(path_, line, "points", "a sweep has axes: or points:, not both");
                points.reset(entry.second);
                has_points = true;
            } else if (name == "trace") {
                throw located_error(path_, line, "trace",
                                    "a sweep writes no power traces (run one point with gap8sim run "
                                    "DIR/points/N.yaml --trace-dir D)");
            } else {
                const std::string run_key = canonical_name(name, entry.second.IsScalar());
                check_known(path_, entry.first, name, run_key);
                s.fixed.reset(run_key == name ? with_raw(s.fixed, entry.first, entry.second)
                                              : with_value(s.fixed, run_key, entry.first, entry.second));
            }
        }
        if (axes_line && has_points)
            throw located_error(path_, axes_line, "axes", "a sweep has axes: or points:, not both");
        session::read_run_tree(s.fixed, path_); // the fixed keys alone, so that their errors say so
        if (axes_line) read_axes(axes, axes_line, s);
        if (has_points) read_points(points, s);
        return s;
    }

  private:
    static YAML::Node with_raw(const YAML::Node& base, const YAML::Node& key, const YAML::Node& value) {
        YAML::Node out(YAML::NodeType::Map);
        for (const auto& entry : base)
            out.force_insert(entry.first, entry.second);
        out.force_insert(key, value);
        return out;
    }

    std::string checked_name(const YAML::Node& key, const std::string& where, const SweepFile& s,
                             bool scalar_value) {
        if (!key.IsScalar() || key.Scalar().empty())
            throw located_error(path_, line_of(key), where, "a key must be a name");
        const std::string name = canonical_name(key.Scalar(), scalar_value);
        check_known(path_, key, where + "." + key.Scalar(), name);
        if (name == "trace" || name.rfind("trace.", 0) == 0)
            throw located_error(path_, line_of(key), where + "." + key.Scalar(),
                                "a sweep writes no power traces");
        if (const int fixed = find_line(s.fixed, name))
            throw located_error(
                path_, line_of(key), where + "." + key.Scalar(),
                fmt::format("{} is also a fixed key (line {}): give it one place", name, fixed));
        return name;
    }

    void read_axes(const YAML::Node& axes, int line, SweepFile& s) {
        if (!axes.IsMap() || axes.size() == 0)
            throw located_error(
                path_, line, "axes",
                "expected a map of keys to lists of values, e.g. axes: {gamma: [0.125, 0.5]}");
        for (const auto& entry : axes) {
            const std::string name = checked_name(entry.first, "axes", s, true);
            const std::string where = "axes." + entry.first.Scalar();
            if (std::find(s.param_names.begin(), s.param_names.end(), name) != s.param_names.end())
                throw located_error(path_, line_of(entry.first), where,
                                    fmt::format("a second axis of {}", name));
            if (!entry.second.IsSequence() || entry.second.size() == 0)
                throw located_error(path_, line_of(entry.first), where,
                                    "expected a non-empty list of values");
            Axis axis{.name = name, .key = entry.first, .values = {}};
            std::set<std::string> seen;
            for (size_t i = 0; i < entry.second.size(); ++i) {
                const YAML::Node v = entry.second[i];
                const std::string at = fmt::format("{}[{}]", where, i);
                if (!v.IsScalar()) throw located_error(path_, line_of(v), at, "expected a value");
                if (!seen.insert(v.Scalar()).second)
                    throw located_error(path_, line_of(v), at,
                                        fmt::format("{} twice in the axis", v.Scalar()));
                axis.values.push_back(v);
            }
            s.param_names.push_back(name);
            s.axes.push_back(std::move(axis));
        }
    }

    void read_points(const YAML::Node& points, SweepFile& s) {
        if (!points.IsSequence() || points.size() == 0)
            throw located_error(path_, line_of(points), "points",
                                "expected a non-empty list of maps, e.g. points: [{gamma: 0.125, cores: 8}]");
        for (size_t i = 0; i < points.size(); ++i) {
            const YAML::Node p = points[i];
            const std::string where = fmt::format("points[{}]", i);
            if (!p.IsMap()) throw located_error(path_, line_of(p), where, "expected a map of keys to values");
            std::vector<Assignment> point;
            for (const auto& entry : p) {
                const std::string name = checked_name(entry.first, where, s, entry.second.IsScalar());
                if (!entry.second.IsScalar())
                    throw located_error(path_, line_of(entry.first), where + "." + entry.first.Scalar(),
                                        "expected a value");
                for (const Assignment& a : point)
                    if (a.name == name)
                        throw located_error(path_, line_of(entry.first), where + "." + entry.first.Scalar(),
                                            fmt::format("{} twice in the point", name));
                point.push_back({name, entry.first, entry.second});
                if (std::find(s.param_names.begin(), s.param_names.end(), name) == s.param_names.end())
                    s.param_names.push_back(name);
            }
            s.points.push_back(std::move(point));
        }
    }

    const std::string& path_;
};

} // namespace

std::string canonical_name(const std::string& name, bool scalar_value) {
    if (name == "network" && scalar_value) return "network.block";
    for (const ShortForm& f : kShortForms)
        if (name == f.name) return f.run_key;
    return name;
}

YAML::Node with_value(const YAML::Node& base, const std::string& name, const YAML::Node& key,
                      const YAML::Node& value) {
    const int line = line_of(value) ? line_of(value) : line_of(key);
    return set_path(base, components(name), 0, line, value);
}

SweepFile read_sweep_file(const std::string& path) { return SweepReader(path).read(); }

} // namespace gap8::sweep
