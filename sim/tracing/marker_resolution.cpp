#include "sim/tracing/marker_resolution.h"

#include <algorithm>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

namespace {

uint64_t period_ps(uint32_t rate) {
    TraceInfo info;
    info.sample_rate_Hz = rate;
    return info.sample_period_ps();
}

/// The window holding an edge at `t` (kernels/run/power_run.cpp: the sample whose window ends at or after t).
uint64_t window_of(uint64_t t, uint64_t period) { return t == 0 ? 0 : (t + period - 1) / period - 1; }

} // namespace

MarkerResolution marker_resolution(const std::vector<std::vector<TimedLayer>>& frames, uint32_t rate) {
    MarkerResolution m;
    const uint64_t p = period_ps(rate);
    uint64_t shortest = std::numeric_limits<uint64_t>::max();
    auto check = [&](uint64_t a, uint64_t b, size_t frame, int layer, const std::string& name) {
        if (b < a) return;
        shortest = std::min(shortest, b - a);
        if (window_of(a, p) == window_of(b, p))
            m.unmarked.push_back({frame, layer, name, (double)(b - a) * 1e-12});
    };
    for (size_t f = 0; f < frames.size(); ++f) {
        const auto& layers = frames[f];
        for (size_t l = 0; l < layers.size(); ++l)
            check(layers[l].start_ps, layers[l].end_ps, f, (int)l, layers[l].name);
        if (f + 1 < frames.size() && !layers.empty() && !frames[f + 1].empty())
            check(layers.back().end_ps, frames[f + 1].front().start_ps, f, -1, "between frames");
    }
    m.shortest_s = shortest == std::numeric_limits<uint64_t>::max() ? 0.0 : (double)shortest * 1e-12;
    for (uint32_t r : kLoggerRates) // slowest first
        if (shortest != std::numeric_limits<uint64_t>::max() && period_ps(r) <= shortest) {
            m.resolving_rate_Sps = r;
            break;
        }
    return m;
}

std::string marker_resolution_warning(const MarkerResolution& m, uint32_t rate) {
    if (m.unmarked.empty()) return "";
    // One entry per layer, in the order of the first unmarked frame: "B1.add (layer 5, 0.13 ms, 3 frames)".
    struct Entry {
        std::string name;
        int layer;
        double min_s, max_s;
        size_t count;
    };
    std::vector<Entry> entries;
    for (const UnmarkedInterval& u : m.unmarked) {
        auto it =
            std::find_if(entries.begin(), entries.end(), [&](const Entry& e) { return e.layer == u.layer; });
        if (it == entries.end()) {
            entries.push_back({u.name, u.layer, u.duration_s, u.duration_s, 1});
        } else {
            it->min_s = std::min(it->min_s, u.duration_s), it->max_s = std::max(it->max_s, u.duration_s);
            ++it->count;
        }
    }
    std::string list;
    for (const Entry& e : entries) {
        std::string when = e.min_s == e.max_s ? fmt::format("{:.3g} ms", e.min_s * 1e3)
                                              : fmt::format("{:.3g}-{:.3g} ms", e.min_s * 1e3, e.max_s * 1e3);
        std::string what = e.layer >= 0 ? fmt::format("{} (layer {}, {}", e.name, e.layer, when)
                                        : fmt::format("the time between two frames ({}", when);
        list += fmt::format("{}{}{})", list.empty() ? "" : ", ", what,
                            e.count > 1 ? fmt::format(", {} frames", e.count) : "");
    }
    std::string fix =
        m.resolving_rate_Sps
            ? fmt::format("--sample-rate {} (spacing {:.4g} ms, the shortest layer {:.4g} ms) resolves "
                          "every one",
                          m.resolving_rate_Sps, period_ps(m.resolving_rate_Sps) * 1e-9, m.shortest_s * 1e3)
            : fmt::format("no RocketLogger rate resolves them (64000 Sps: {:.4g} ms; the shortest "
                          "layer: {:.4g} ms)",
                          period_ps(64000) * 1e-9, m.shortest_s * 1e3);
    return fmt::format(
        "at {} Sps ({:.4g} ms a sample) the layer pad cannot mark {}: both edges of each fall in "
        "one sample, so DI1 shows no toggle for it (the trace's comment lists those samples, and "
        "gap8sim trace reads them; a logger at this rate would miss them); {}",
        rate, period_ps(rate) * 1e-9, list, fix);
}

} // namespace gap8::trace
