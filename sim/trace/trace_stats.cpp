#include "sim/trace/trace_stats.h"

#include "sim/trace/rld_format.h"

namespace gap8::trace {

void SeriesStats::add(double v) {
    if (count == 0 || v < min) min = v;
    if (count == 0 || v > max) max = v;
    sum += v;
    ++count;
}

TraceStats compute_stats(RowSource& source) {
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
    MarkerTracker markers(info);
    std::vector<int64_t> row;
    double dt = info.sample_period_s();
    while (source.next_row(row)) {
        for (size_t k = 0; k < row.size(); ++k)
            s.channels[k].add(si_value(info, row, (int)k));
        size_t at = 0, e = 0;
        double total = 0;
        for (const Domain& d : domains) {
            s.derived[at++].add(current_A(info, d, row));
            if (d.has_power()) {
                double p = power_W(info, d, row);
                s.derived[at++].add(p);
                s.energy_J[e++] += p * dt;
                total += p;
            }
        }
        if (any_power) s.derived[at].add(total), s.energy_J[e] += total * dt;
        markers.add_row(row);
        ++s.samples;
    }
    s.duration_s = (double)s.samples * dt;
    s.markers = source.file_markers();
    if (s.markers.empty()) s.markers = markers.finish();
    return s;
}

} // namespace gap8::trace
