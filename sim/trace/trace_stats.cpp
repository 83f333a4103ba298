#include "sim/trace/trace_stats.h"

#include <cmath>
#include <map>

#include "sim/trace/rld_format.h"
#include "sim/trace/sample_stats.h"

namespace gap8::trace {

void SeriesStats::add(double v) {
    if (count == 0 || v < min) min = v;
    if (count == 0 || v > max) max = v;
    sum += v;
    ++count;
}

std::vector<double> IntervalStats::power_W() const {
    std::vector<double> p;
    if (duration_s <= 0) return p;
    for (double e : energy_J)
        p.push_back(e / duration_s);
    return p;
}

namespace {} // namespace

TraceStats compute_stats(RowSource& source, std::optional<MarkerConvention> convention) {
    const TraceInfo& info = source.info();
    TraceStats s;
    for (const Channel& ch : info.channels)
        s.channels.push_back({ch.name, unit_symbol(ch.unit)});
    std::vector<Domain> domains = find_domains(info);
    bool any_power = false;
    for (const Domain& d : domains) {
        s.derived.push_back({d.label + "_current", "A"});
        if (d.has_power()) s.derived.push_back({d.label + "_power", "W"}), s.energy_names.push_back(d.label);
        any_power |= d.has_power();
    }
    if (any_power) s.derived.push_back({"total_power", "W"}), s.energy_names.push_back("total");
    s.energy_J.assign(s.energy_names.size(), 0.0);
    s.convention = convention_name(convention_of(info, convention));
    MarkerTracker markers(info, convention);
    const EdgeGroups groups = edge_groups(info.comment);
    uint64_t file_changes = 0; // the file's own markers (a tidy CSV's layer column)
    const int di1 = info.find("DI1"), di2 = info.find("DI2");
    // The cumulative energies at every sample where a layer or a frame can start or end (a DI level or
    // the layer changes, a listed group): each interval's energy is the difference of two of them.
    std::map<uint64_t, std::vector<double>> at;
    std::vector<int64_t> row, prev;
    std::string prev_layer;
    std::vector<std::pair<uint64_t, uint64_t>> frames; // DI2 high [first, end)
    bool frame_high = false;
    double dt = info.sample_period_s();
    while (source.next_row(row)) {
        uint64_t k = s.samples;
        bool mark = k == 0 || groups.count.count(k) || (di1 >= 0 && row[di1] != prev[di1]) ||
                    (di2 >= 0 && row[di2] != prev[di2]);
        for (size_t c = 0; c < row.size(); ++c)
            s.channels[c].add(si_value(info, row, (int)c));
        size_t d_at = 0, e = 0;
        double total = 0;
        std::vector<double> before = s.energy_J;
        for (const Domain& d : domains) {
            s.derived[d_at++].add(current_A(info, d, row));
            if (d.has_power()) {
                double p = power_W(info, d, row);
                s.derived[d_at++].add(p);
                s.energy_J[e++] += p * dt;
                total += p;
            }
        }
        if (any_power) s.derived[d_at].add(total), s.energy_J[e] += total * dt;
        markers.add_row(row);
        if (source.file_marker_changes() != file_changes)
            mark = true, file_changes = source.file_marker_changes();
        if (markers.current() != prev_layer) mark = true, prev_layer = markers.current();
        if (mark) at[k] = before;
        bool frame_now = di2 >= 0 && row[di2] != 0;
        if (frame_now && !frame_high) frames.push_back({k, k});
        if (!frame_now && frame_high) frames.back().second = k;
        frame_high = frame_now;
        prev = row;
        ++s.samples;
    }
    at[s.samples] = s.energy_J;
    if (frame_high) frames.back().second = s.samples;
    s.duration_s = (double)s.samples * dt;
    s.markers = source.file_markers();
    if (s.markers.empty()) s.markers = markers.finish();

    auto interval = [&](const std::string& name, uint64_t a, uint64_t b) {
        IntervalStats iv{name, a, b, -1, (double)a * dt, (double)(b - a) * dt, {}};
        auto ea = at.find(a), eb = at.find(b);
        if (!s.energy_names.empty() && ea != at.end() && eb != at.end())
            for (size_t i = 0; i < s.energy_names.size(); ++i)
                iv.energy_J.push_back(eb->second[i] - ea->second[i]);
        return iv;
    };
    // A gap8sim run's DI2 interval can hold several frames (the frame pad fell and rose inside one sample):
    // its N layers per frame split it, at the first layer of each frame after the first.
    if (const size_t n = marker_names(info.comment).size(); n && info.comment.starts_with("gap8sim run")) {
        std::vector<std::pair<uint64_t, uint64_t>> split;
        for (const auto& [a, b] : frames) {
            std::vector<uint64_t> starts;
            for (const Marker& m : s.markers)
                if (m.first_sample >= a && m.end_sample <= b) starts.push_back(m.first_sample);
            uint64_t from = a;
            for (size_t i = n; i < starts.size(); i += n)
                split.push_back({from, starts[i]}), from = starts[i];
            split.push_back({from, b});
        }
        frames = split;
    }
    for (const auto& [a, b] : frames)
        s.frames.push_back(interval("frame " + std::to_string(s.frames.size()), a, b));
    for (size_t f = 0; f < s.frames.size(); ++f)
        s.frames[f].frame = (int)f;
    for (const Marker& m : s.markers) {
        IntervalStats iv = interval(m.name, m.first_sample, m.end_sample);
        for (const IntervalStats& f : s.frames)
            if (m.first_sample >= f.first_sample && m.first_sample <= f.end_sample &&
                m.end_sample <= f.end_sample)
                iv.frame = f.frame;
        s.layers.push_back(iv);
    }
    // Per name, in the order of first appearance: mean and standard deviation over its occurrences.
    std::vector<std::vector<const IntervalStats*>> by_name;
    for (const IntervalStats& iv : s.layers) {
        size_t i = 0;
        while (i < s.per_name.size() && s.per_name[i].name != iv.name)
            ++i;
        if (i == s.per_name.size()) {
            LayerSummary l;
            l.name = iv.name;
            s.per_name.push_back(l), by_name.emplace_back();
        }
        by_name[i].push_back(&iv);
    }
    for (size_t i = 0; i < s.per_name.size(); ++i) {
        LayerSummary& sum = s.per_name[i];
        std::vector<double> durations;
        for (const IntervalStats* iv : by_name[i])
            durations.push_back(iv->duration_s);
        sum.count = durations.size();
        sum.mean_duration_s = mean_of(durations), sum.sd_duration_s = sd_of(durations);
        bool energies = true;
        for (const IntervalStats* iv : by_name[i])
            energies = energies && iv->energy_J.size() == s.energy_names.size() && !s.energy_names.empty();
        if (!energies) continue;
        for (size_t e = 0; e < s.energy_names.size(); ++e) {
            std::vector<double> v;
            for (const IntervalStats* iv : by_name[i])
                v.push_back(iv->energy_J[e]);
            sum.mean_energy_J.push_back(mean_of(v)), sum.sd_energy_J.push_back(sd_of(v));
            sum.mean_power_W.push_back(sum.mean_duration_s > 0 ? mean_of(v) / sum.mean_duration_s : 0.0);
        }
    }
    return s;
}

} // namespace gap8::trace
