#include "sim/sweep/points.h"

#include <fmt/format.h>

#include "sim/config/config.h"

namespace gap8::sweep {

size_t point_count(const SweepFile& s) {
    if (!s.points.empty()) return s.points.size();
    size_t n = 1;
    for (const Axis& a : s.axes)
        n *= a.values.size();
    return n;
}

namespace {

Point make_point(const SweepFile& s, int index, const std::vector<Assignment>& values) {
    Point p;
    p.index = index;
    p.tree.reset(s.fixed);
    for (const Assignment& a : values) {
        p.tree.reset(with_value(p.tree, a.name, a.key, a.value));
        p.params.emplace_back(a.name, a.value);
    }
    // A `points:` entry that leaves a parameter out: the run file's (or the default) choice, shown empty.
    std::vector<std::pair<std::string, YAML::Node>> ordered;
    for (const std::string& name : s.param_names) {
        YAML::Node v;
        for (const auto& [n, value] : p.params)
            if (n == name) v.reset(value);
        ordered.emplace_back(name, v);
    }
    p.params = std::move(ordered);
    p.choices = session::read_run_tree(p.tree, s.path);
    if (p.choices.trace_dir || p.choices.sample_rate_Hz)
        throw config::ConfigError(fmt::format("{}: point {}: a sweep writes no power traces", s.path, index));
    return p;
}

} // namespace

std::vector<Point> expand(const SweepFile& s) {
    std::vector<Point> out;
    if (!s.points.empty()) {
        for (size_t i = 0; i < s.points.size(); ++i)
            out.push_back(make_point(s, static_cast<int>(i), s.points[i]));
        return out;
    }
    const size_t n = point_count(s);
    out.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        // Mixed radix, the last axis the fastest digit.
        std::vector<Assignment> values(s.axes.size());
        size_t rest = i;
        for (size_t a = s.axes.size(); a-- > 0;) {
            const Axis& axis = s.axes[a];
            values[a] = {axis.name, axis.key, axis.values[rest % axis.values.size()]};
            rest /= axis.values.size();
        }
        out.push_back(make_point(s, static_cast<int>(i), values));
    }
    return out;
}

std::string params_text(const Point& p) {
    std::string out;
    for (const auto& [name, value] : p.params)
        out += fmt::format("{}{}={}", out.empty() ? "" : " ", name,
                           value.IsDefined() && !value.IsNull() ? value.Scalar() : "-");
    return out;
}

} // namespace gap8::sweep
