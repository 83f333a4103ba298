#include "sim/regress/metrics.h"

#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "sim/config/closest_name.h"

namespace gap8::regress {

std::optional<std::size_t> find_metric(std::string_view name) {
    for (std::size_t i = 0; i < kMetricCount; ++i)
        if (name == kMetrics[i].name) return i;
    return std::nullopt;
}

std::size_t metric_index(std::string_view name, std::string_view where) {
    if (const std::optional<std::size_t> i = find_metric(name)) return *i;
    std::vector<std::string> names;
    for (const Metric& m : kMetrics)
        names.emplace_back(m.name);
    const std::string near = config::closest_name(name, names);
    throw std::invalid_argument(fmt::format("{}: unknown metric '{}' ({}the metrics: {})", where, name,
                                            near.empty() ? "" : "did you mean " + near + "? ",
                                            metric_names()));
}

std::string metric_names() {
    std::string out;
    for (const Metric& m : kMetrics)
        out += (out.empty() ? "" : ", ") + std::string(m.name);
    return out;
}

MetricValues layer_values(const run::LayerStats& layer) {
    return {static_cast<double>(layer.cluster_cycles), static_cast<double>(layer.fc_cycles),
            static_cast<double>(layer.dma_in_bytes + layer.dma_out_bytes),
            static_cast<double>(layer.l3_bytes), layer.energy.total_J() * 1e6};
}

std::string format_value(std::size_t metric, double value) {
    if (kMetrics[metric].integer) return fmt::format("{}", static_cast<uint64_t>(value));
    return fmt::format("{}", value);
}

} // namespace gap8::regress
