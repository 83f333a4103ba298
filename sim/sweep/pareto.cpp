#include "sim/sweep/pareto.h"

#include <cstddef>

namespace gap8::sweep {

std::vector<bool> pareto_front(const std::vector<Objective2>& points, bool max_x, bool max_y) {
    // n is a sweep's points (tens to thousands): the quadratic test is plain and fast enough.
    auto better_eq = [](double a, double b, bool max) { return max ? a >= b : a <= b; };
    auto better = [](double a, double b, bool max) { return max ? a > b : a < b; };
    std::vector<bool> front(points.size(), true);
    for (std::size_t i = 0; i < points.size(); ++i)
        for (std::size_t j = 0; j < points.size() && front[i]; ++j) {
            if (i == j) continue;
            const Objective2 &a = points[j], &b = points[i];
            if (better_eq(a.x, b.x, max_x) && better_eq(a.y, b.y, max_y) &&
                (better(a.x, b.x, max_x) || better(a.y, b.y, max_y)))
                front[i] = false;
        }
    return front;
}

} // namespace gap8::sweep
