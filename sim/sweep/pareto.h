#pragma once
// The Pareto front of points in two objectives.
#include <vector>

namespace gap8::sweep {

struct Objective2 {
    double x = 0, y = 0;
};

/// For each point, whether it is on the front: no other point is at least as good in both objectives and
/// better in one (`max_x`/`max_y`: larger is better in that objective, else smaller). Equal points are
/// all on the front.
std::vector<bool> pareto_front(const std::vector<Objective2>& points, bool max_x, bool max_y);

} // namespace gap8::sweep
