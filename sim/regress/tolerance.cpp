#include "sim/regress/tolerance.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8::regress {

Tolerances::Tolerances() {
    for (std::size_t i = 0; i < kMetricCount; ++i)
        pct[i] = kMetrics[i].default_tolerance_pct;
}

void Tolerances::set(const std::string& assignment) {
    const std::size_t eq = assignment.find('=');
    if (eq == std::string::npos)
        throw std::invalid_argument(
            fmt::format("--tolerance {}: expected METRIC=PCT, e.g. cluster_cycles=2", assignment));
    const std::size_t m = metric_index(assignment.substr(0, eq), "--tolerance " + assignment);
    std::string text = assignment.substr(eq + 1);
    if (!text.empty() && text.back() == '%') text.pop_back();
    char* end = nullptr;
    errno = 0;
    const double value = text.empty() ? NAN : std::strtod(text.c_str(), &end);
    if (text.empty() || errno || *end != '\0' || !std::isfinite(value) || value < 0 || value > 100)
        throw std::invalid_argument(fmt::format(
            "--tolerance {}: the tolerance is a percentage of the baseline value, 0 to 100, got '{}'",
            assignment, assignment.substr(eq + 1)));
    pct[m] = value;
}

bool Tolerances::within(std::size_t metric, double baseline, double now) const {
    return std::fabs(now - baseline) <= std::fabs(baseline) * pct[metric] / 100.0;
}

} // namespace gap8::regress
