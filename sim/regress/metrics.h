#pragma once
// The per-layer metrics a cycle regression keeps and compares: one table, so that the baseline's fields,
// the tolerances' names, the defaults and the documentation come from the same rows.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "kernels/run/network_run.h"

namespace gap8::regress {

struct Metric {
    const char* name;             ///< the baseline's field and --tolerance's METRIC, "cluster_cycles"
    bool integer;                 ///< a count (written and compared as an integer)
    double default_tolerance_pct; ///< how far it may move, % of the baseline value, unless --tolerance
    const char* what;             ///< one line for --help and the README
};

/// Cycles and bytes are exact by default; energy moves by floating-point rounding only (1e-12 relative)
/// as long as the power model and the activity are the same, so 0.1 % flags any change of a coefficient,
/// a supply or the activity that matters and no difference in the order of a sum.
inline constexpr std::array<Metric, 5> kMetrics = {{
    {"cluster_cycles", true, 0.0, "cluster cycles between the layer's two GPIO markers"},
    {"fc_cycles", true, 0.0, "FC (SoC) cycles between the same markers"},
    {"dma_bytes", true, 0.0, "cluster DMA bytes, L2 -> L1 plus L1 -> L2"},
    {"l3_bytes", true, 0.0, "HyperRAM -> L2 bytes that arrived during the layer"},
    {"energy_uJ", false, 0.1, "energy of both supply domains between the markers (the power model), uJ"},
}};
inline constexpr std::size_t kMetricCount = kMetrics.size();

/// One value per metric, in kMetrics' order; unset: the baseline does not hold the metric.
using MetricValues = std::array<std::optional<double>, kMetricCount>;

/// The index of `name` in kMetrics, or nullopt.
std::optional<std::size_t> find_metric(std::string_view name);
/// The index of `name` in kMetrics; an unknown name throws std::invalid_argument naming `where`, the
/// metrics and the nearest one ("did you mean cluster_cycles?").
std::size_t metric_index(std::string_view name, std::string_view where);
/// "cluster_cycles, fc_cycles, dma_bytes, l3_bytes, energy_uJ"
std::string metric_names();

/// The metrics of one layer as the run measured them.
MetricValues layer_values(const run::LayerStats& layer);

/// The value as the baseline writes it and the diff prints it: an integer for a count, else with the
/// shortest decimal that reads back as the same double.
std::string format_value(std::size_t metric, double value);

} // namespace gap8::regress
