#include "kernels/run/power_run.h"

#include <algorithm>

namespace gap8::run {
namespace {

/// The sample whose window ends at or after `t` (the window holding an edge at `t`): where the edge shows.
uint64_t sample_of(TimePs t, TimePs period) { return t == 0 ? 0 : (t + period - 1) / period - 1; }

/// The level of a pad that starts low and flips at each of `edges`, at each window's end (the last window
/// ends with the run, after every edge).
std::vector<uint8_t> levels(const std::vector<TimePs>& edges, size_t samples, TimePs period) {
    std::vector<uint8_t> out(samples, 0);
    size_t next = 0;
    uint8_t level = 0;
    for (size_t k = 0; k < samples; ++k) {
        while (next < edges.size() && (k + 1 == samples || edges[next] <= TimePs(k + 1) * period)) {
            level ^= 1;
            ++next;
        }
        out[k] = level;
    }
    return out;
}

} // namespace

power::PowerPoint power_point(Gap8Soc& soc) {
    const Gap8Params& p = soc.params();
    return {.fc_clock = &soc.fc_domain(),
            .cl_clock = &soc.cluster().domain(),
            .fc_vdd_v = p.clocks.fc_vdd_v,
            .cl_vdd_v = p.clocks.cl_vdd_v,
            .cluster_cores = 8, // GAP8's cluster: the cores a run does not use are there, gated, and leak
            .tcdm_banks = int(p.cluster.tcdm_banks),
            .fc_icache_line_bytes = p.fc.icache.line_bytes,
            .cl_icache_line_bytes = p.cluster.icache.line_bytes};
}

trace::PowerSeries power_series(const power::PowerSampler& sampler, uint32_t sample_rate_Hz,
                                const power::PowerPoint& point, const std::vector<TimePs>& layer_edges,
                                const std::vector<TimePs>& frame_edges,
                                const std::vector<std::string>& names) {
    trace::PowerSeries s;
    s.sample_rate_Hz = sample_rate_Hz;
    s.fc_vdd_V = point.fc_vdd_v;
    s.cl_vdd_V = point.cl_vdd_v;
    // The trace's header names the clocks the run started at.
    s.fc_mhz = point.fc_clock->frequency_mhz_at(0);
    s.cl_mhz = point.cl_clock->frequency_mhz_at(0);
    s.fc_J = sampler.fc_J();
    s.cl_J = sampler.cl_J();
    const TimePs period = sampler.period_ps();
    s.run_end_ps = sampler.end_ps();
    s.di1 = levels(layer_edges, s.samples(), period);
    s.di2 = levels(frame_edges, s.samples(), period);
    s.layer_names = names;
    const size_t per_frame = names.size() + 1;
    for (size_t e = 0; e + 1 < layer_edges.size(); ++e) {
        const size_t k = e % per_frame;
        if (k == names.size()) continue; // between two inferences
        s.layers.push_back(
            {names[k], sample_of(layer_edges[e], period), sample_of(layer_edges[e + 1], period)});
    }
    return s;
}

} // namespace gap8::run
