#pragma once
// The points of a sweep: the cartesian product of its axes (the first axis slowest, the last fastest, as
// nested loops in file order) or its `points:` list, each a run file's choices, checked as a run file is.
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/session/run_config.h"
#include "sim/sweep/sweep_file.h"

namespace gap8::sweep {

struct Point {
    int index = 0;                                          ///< 0-based, in expansion order
    std::vector<std::pair<std::string, YAML::Node>> params; ///< the sweep's param_names, each's value
    YAML::Node tree;                                        ///< the run file's tree of the point
    session::RunChoices choices;                            ///< the tree read as a run file
};

/// The number of points `s` describes (the product of the axes' lengths, the `points:` list's length, 1
/// with neither), without expanding them.
size_t point_count(const SweepFile& s);

/// Every point, each checked as a run file (an error names the sweep file and the line of the value).
std::vector<Point> expand(const SweepFile& s);

/// "network.gamma=0.25 cores=4": a point's parameters in one line.
std::string params_text(const Point& p);

} // namespace gap8::sweep
