#include "sim/regress/compare.h"

#include <map>

#include <fmt/format.h>

namespace gap8::regress {

bool LayerComparison::failed() const {
    if (presence != Presence::Both) return true;
    for (const ValueMove& m : moves)
        if (m.beyond) return true;
    return false;
}

std::size_t RunComparison::failed_layers() const {
    std::size_t n = 0;
    for (const LayerComparison& l : layers)
        n += l.failed();
    return n;
}

RunComparison compare_run(const RunRecord& baseline, const std::vector<LayerRecord>& now,
                          const std::vector<std::size_t>& metrics, const Tolerances& tolerances) {
    RunComparison c;
    c.run = baseline.name;
    std::map<std::string, const LayerRecord*> measured;
    for (const LayerRecord& l : now)
        measured[layer_label(l)] = &l;
    for (const LayerRecord& b : baseline.layers) {
        LayerComparison lc;
        lc.label = layer_label(b);
        const auto it = measured.find(lc.label);
        if (it == measured.end()) {
            lc.presence = LayerComparison::Presence::Missing;
            c.layers.push_back(std::move(lc));
            continue;
        }
        for (const std::size_t m : metrics) {
            const double before = *b.values[m], after = *it->second->values[m];
            ++c.values_compared;
            if (after != before) lc.moves.push_back({m, before, after, !tolerances.within(m, before, after)});
        }
        measured.erase(it);
        c.layers.push_back(std::move(lc));
    }
    for (const LayerRecord& l : now) // in the run's order
        if (measured.count(layer_label(l)))
            c.layers.push_back({layer_label(l), LayerComparison::Presence::New, {}});
    return c;
}

std::string move_text(const ValueMove& m, const Tolerances& tolerances) {
    const double delta = m.now - m.baseline;
    const std::string pct =
        m.baseline != 0 ? fmt::format("{:+.3g} %", delta / m.baseline * 100.0) : std::string("from 0");
    const std::string d = kMetrics[m.metric].integer ? fmt::format("{:+}", static_cast<int64_t>(delta))
                                                     : fmt::format("{:+.6g}", delta);
    return fmt::format("{} {} -> {} ({}, {}; tolerance {} %)", kMetrics[m.metric].name,
                       format_value(m.metric, m.baseline), format_value(m.metric, m.now), d, pct,
                       tolerances.pct[m.metric]);
}

std::string failure_text(const RunComparison& c, const Tolerances& tolerances) {
    if (!c.error.empty()) return fmt::format("  {}: {}\n", c.run, c.error);
    std::string out;
    for (const LayerComparison& l : c.layers) {
        if (!l.failed()) continue;
        if (l.presence == LayerComparison::Presence::Missing) {
            out += fmt::format("  {} {}: in the baseline, not in this run\n", c.run, l.label);
            continue;
        }
        if (l.presence == LayerComparison::Presence::New) {
            out += fmt::format("  {} {}: in this run, not in the baseline\n", c.run, l.label);
            continue;
        }
        for (const ValueMove& m : l.moves)
            if (m.beyond) out += fmt::format("  {} {}: {}\n", c.run, l.label, move_text(m, tolerances));
    }
    return out;
}

} // namespace gap8::regress
