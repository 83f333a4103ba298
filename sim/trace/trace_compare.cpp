#include "sim/trace/trace_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "sim/trace/edge_match.h"
#include "sim/trace/sample_stats.h"

namespace gap8::trace {

std::optional<double> diff_pct(double a, double b) {
    if (a == 0) return std::nullopt;
    return (b - a) / a * 100.0;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// "fc (power), cl (current only)", or "no current channel of domain 1 or 2".
std::string describe(const std::vector<Domain>& domains) {
    std::string out;
    for (const Domain& d : domains)
        out += fmt::format("{}{} ({})", out.empty() ? "" : ", ", d.label,
                           d.has_power() ? "power" : "current only");
    return out.empty() ? "no current channel of domain 1 or 2" : out;
}

/// Dropped edges a comparison tolerates: a quarter of the simulated ones, at least one.
size_t allowed_missing(size_t edges) { return std::max<size_t>(1, edges / 4); }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::string layer_label(const std::vector<Marker>& layers, int i) {
    return fmt::format("{} (layer {})", layers[(size_t)i].name, i);
}

std::string spacing_text(const TraceInfo& info) {
    return fmt::format("{:.4g} ms at {} Sps", info.sample_period_s() * 1e3, info.sample_rate_Hz);
}

/// The trace starts at the simulated reset (a gap8sim run): DI1 was 0 before its first sample.
bool starts_at_reset(const Trace& t) { return t.info.comment.starts_with("gap8sim run"); }
/// The trace holds each DI level at its sample window's end (the files of gap8sim run, whose comment has
/// run_samples=), so an edge at sample k happened in window k; a logger samples the level at the sample's
/// time, and the edge happened in the window before.
bool level_at_end(const Trace& t) { return t.info.comment.find("run_samples=") != std::string::npos; }

/// Mean SI value of channel `k` over the trace.
double channel_mean(const Trace& t, int k) {
    double sum = 0;
    for (size_t r = 0; r < t.rows(); ++r)
        sum += si_value(t.info, t.row(r), k);
    return t.rows() ? sum / (double)t.rows() : 0.0;
}

/// Everything the two alignments share.
struct Context {
    const std::vector<Marker>& layers;
    const PowerIntegral &pm, &ps;
    const Trace &measured, &simulated;
    double dt_m, dt_s;
    const std::string &mname, &sname;
    CompareResult& r;

    /// A row of layers first..last: simulated [sim_t0, sim_t1], measured per comparison.
    void add_row(size_t first, size_t last, double sim_t0, double sim_t1, const std::vector<double>& meas_t0,
                 const std::vector<double>& meas_t1, bool meas_duration) {
        LayerComparison row;
        for (size_t l = first; l <= last; ++l) {
            row.name += (row.name.empty() ? "" : "+") + layers[l].name;
            row.sim_layers.push_back(l);
        }
        row.sim_start_s = sim_t0;
        row.sim_duration_s = sim_t1 - sim_t0;
        row.sim_energy_J = ps.integral(sim_t0, sim_t1);
        std::vector<double> durations, energies, starts;
        row.meas_domain_J.assign(ps.domain_count(), 0.0);
        for (size_t k = 0; k < meas_t0.size(); ++k) {
            double e = pm.integral(meas_t0[k], meas_t1[k]);
            durations.push_back(meas_t1[k] - meas_t0[k]), energies.push_back(e), starts.push_back(meas_t0[k]);
            row.frames.push_back({k, meas_t0[k], meas_t1[k] - meas_t0[k], e});
            for (size_t d = 0; d < ps.domain_count(); ++d)
                row.meas_domain_J[d] += pm.integral(meas_t0[k], meas_t1[k], (int)d) / (double)meas_t0.size();
        }
        row.meas_start_s = starts.empty() ? 0.0 : starts[0];
        if (meas_duration) row.meas_duration_s = mean_of(durations);
        row.meas_energy_J = mean_of(energies);
        if (meas_t0.size() > 1) {
            if (meas_duration) row.meas_duration_sd_s = sd_of(durations);
            row.meas_energy_sd_J = sd_of(energies);
        } else {
            row.frames.clear();
        }
        for (size_t d = 0; d < ps.domain_count(); ++d)
            row.sim_domain_J.push_back(ps.integral(sim_t0, sim_t1, (int)d));
        r.layers.push_back(row);
    }
};

/// The spans of all comparisons: gain, power ratio, per-domain gains.
struct Spans {
    double sim_J = 0, meas_J = 0, sim_s = 0, meas_s = 0;
    std::vector<double> sim_domain_J, meas_domain_J;
    bool first = true;

    void add(Context& c, double sim_t0, double sim_t1, double meas_t0, double meas_t1, FrameComparison* f) {
        double s = c.ps.integral(sim_t0, sim_t1), m = c.pm.integral(meas_t0, meas_t1);
        if (first) {
            first = false;
            c.r.sim_span_start_s = sim_t0, c.r.sim_span_end_s = sim_t1;
            c.r.meas_span_start_s = meas_t0, c.r.meas_span_end_s = meas_t1;
            c.r.sim_span_J = s, c.r.meas_span_J = m;
        }
        sim_J += s, meas_J += m, sim_s += sim_t1 - sim_t0, meas_s += meas_t1 - meas_t0;
        sim_domain_J.resize(c.ps.domain_count()), meas_domain_J.resize(c.ps.domain_count());
        for (size_t d = 0; d < c.ps.domain_count(); ++d) {
            sim_domain_J[d] += c.ps.integral(sim_t0, sim_t1, (int)d);
            meas_domain_J[d] += c.pm.integral(meas_t0, meas_t1, (int)d);
        }
        if (f) {
            f->gain = s != 0 ? m / s : kNaN;
            f->meas_span_start_s = meas_t0, f->meas_span_end_s = meas_t1;
        }
    }

    void finish(CompareResult& r) const {
        r.gain = sim_J != 0 ? meas_J / sim_J : kNaN;
        r.power_ratio = meas_s > 0 ? r.gain * sim_s / meas_s : r.gain;
        for (size_t d = 0; d < sim_domain_J.size(); ++d)
            r.domain_gain.push_back(sim_domain_J[d] != 0 ? meas_domain_J[d] / sim_domain_J[d] : kNaN);
    }
};

/// One comparison's pairing: per simulated edge its measured edge (index into the measured list) or -1,
/// and the edge's time in the measured trace.
struct Pairing {
    std::vector<int> partner;
    std::vector<double> meas_at;
    double offset_s = 0;
    std::string estimate;
    double region_lo_s = 0, region_hi_s = 0; ///< the measured time this comparison may use for its span
    size_t matched = 0, extra = 0;
};

void align_on_edges(Context& c, const std::vector<MeasuredEdge>& medges, bool toggle, bool merging) {
    CompareResult& r = c.r;
    const auto& layers = c.layers;
    std::vector<LayerEdge> edges = layer_edges(layers, toggle);
    const size_t n = edges.size();
    std::vector<double> s_t(n);
    for (size_t i = 0; i < n; ++i)
        s_t[i] = (double)edges[i].sample * c.dt_s;

    // Which simulated edges its own DI1 shows: all boundaries in one sample cancel in pairs.
    std::vector<bool> visible(n, true);
    if (c.simulated.info.find("DI1") >= 0) {
        std::vector<uint64_t> shown = di1_edges(c.simulated, false);
        std::set<uint64_t> at(shown.begin(), shown.end());
        for (size_t i = 0; i < n; ++i)
            visible[i] = at.count(edges[i].sample) > 0;
    }
    // Layers no comparison can resolve: no sample of their own in the simulated trace, or shorter than one
    // measured sample. Their edges may be missing in the measurement without breaking the match.
    std::vector<bool> unresolved(layers.size(), false);
    for (size_t l = 0; l < layers.size(); ++l) {
        const Marker& m = layers[l];
        double d = (double)(m.end_sample - m.first_sample) * c.dt_s;
        std::string why;
        if (m.end_sample == m.first_sample)
            why = fmt::format("shorter than one sample of {} ({}): both its DI1 edges are in sample {}",
                              c.sname, spacing_text(c.simulated.info), m.first_sample);
        else if (d < c.dt_m)
            why = fmt::format("{:.4g} ms in {}, shorter than one sample of {} ({})", d * 1e3, c.sname,
                              c.mname, spacing_text(c.measured.info));
        if (why.empty()) continue;
        unresolved[l] = true;
        r.unresolved.push_back({l, m.name, why});
    }
    auto excused = [&](size_t i) {
        const LayerEdge& e = edges[i];
        return (e.ends >= 0 && unresolved[(size_t)e.ends]) || (e.starts >= 0 && unresolved[(size_t)e.starts]);
    };

    // The edges the pairing sees: the visible ones; a free interval anywhere between two of them is free.
    std::vector<size_t> vis;
    std::vector<double> vs_t;
    std::vector<bool> vfree;
    bool pending_free = false;
    for (size_t i = 0; i < n; ++i) {
        pending_free = pending_free || edges[i].free_before;
        if (!visible[i]) continue;
        vis.push_back(i), vs_t.push_back(s_t[i]), vfree.push_back(!vis.empty() && pending_free);
        pending_free = false;
    }
    if (!vfree.empty()) vfree[0] = false;
    r.sim_edges = vis.size();

    // The comparisons: the whole measured trace, or one per group of measured frames as many as the
    // simulated trace has, when the measurement holds at least twice as many.
    std::vector<std::pair<uint64_t, uint64_t>> mf = frame_intervals(c.measured),
                                               sf = frame_intervals(c.simulated);
    r.meas_frames = mf.size(), r.sim_frames = sf.size();
    size_t group = std::max<size_t>(1, sf.size());
    struct Group {
        std::vector<size_t> edges; ///< indices into medges
        double lo_s, hi_s;         ///< the measured time it may use
    };
    std::vector<Group> groups;
    if (mf.size() >= 2 * group) {
        size_t k = mf.size() / group;
        for (size_t g = 0; g < k; ++g) {
            uint64_t a = mf[g * group].first, b = mf[(g + 1) * group - 1].second;
            Group gr{{},
                     g == 0 ? 0.0 : (double)mf[g * group - 1].second * c.dt_m,
                     g + 1 < k ? (double)mf[(g + 1) * group].first * c.dt_m : c.pm.duration_s()};
            for (size_t j = 0; j < medges.size(); ++j)
                if (medges[j].sample >= a && medges[j].sample <= b) gr.edges.push_back(j);
            groups.push_back(gr);
        }
        if (mf.size() % group)
            r.notes.push_back(
                fmt::format("the last {} of {}'s {} frames are not compared: {} has {} frames a "
                            "comparison",
                            mf.size() % group, c.mname, mf.size(), c.sname, group));
    } else {
        Group all{{}, 0.0, c.pm.duration_s()};
        for (size_t j = 0; j < medges.size(); ++j)
            all.edges.push_back(j);
        groups.push_back(all);
    }

    const double q = c.dt_s + c.dt_m * (merging ? 1.0 + (double)kLevelGapSamples : 1.0);
    std::vector<Pairing> pairings;
    std::string first_error;
    for (size_t g = 0; g < groups.size(); ++g) {
        const Group& gr = groups[g];
        std::vector<double> m_t;
        for (size_t j : gr.edges)
            m_t.push_back(medges[j].at_s);
        EdgeMatch match = match_edges(vs_t, vfree, m_t, q);
        Pairing p;
        p.partner.assign(n, -1);
        for (size_t v = 0; v < vis.size(); ++v)
            if (match.partner[v] >= 0) p.partner[vis[v]] = (int)gr.edges[(size_t)match.partner[v]];
        p.matched = match.matched, p.extra = match.extra;
        size_t missing = 0;
        for (size_t v = 0; v < vis.size(); ++v)
            missing += match.partner[v] < 0 && !excused(vis[v]);
        if (match.matched < 2 || missing > allowed_missing(vis.size())) {
            std::string what = fmt::format(
                "{} and {}: the layers do not match: {} marks {} layers with {} DI1 edges, {} has {} DI1 "
                "edges{}; "
                "the best pairing leaves {} of the simulated edges without a partner (at most {} may be "
                "missing, as dropped edges)",
                c.mname, c.sname, c.sname, layers.size(), vis.size(), c.mname, gr.edges.size(),
                groups.size() > 1 ? fmt::format(" in frames {} to {}", g * group, (g + 1) * group - 1) : "",
                missing, allowed_missing(vis.size()));
            if (groups.size() == 1) throw TraceError(what);
            if (first_error.empty()) first_error = what;
            r.notes.push_back(fmt::format("{}'s frames {} to {} are not compared: {} of the simulated edges "
                                          "have no partner there",
                                          c.mname, g * group, (g + 1) * group - 1, missing));
            continue;
        }
        // The offset: an edge is somewhere in the sample before the first one that shows it, in both traces;
        // when the pairs' windows of offsets intersect (the two clocks agree), its middle, else the median.
        double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
        std::vector<double> mids;
        for (size_t i = 0; i < n; ++i) {
            if (p.partner[i] < 0) continue;
            const MeasuredEdge& m = medges[(size_t)p.partner[i]];
            double ks = (double)edges[i].sample + (level_at_end(c.simulated) ? 1.0 : 0.0);
            lo = std::max(lo, m.lo_s - ks * c.dt_s);
            hi = std::min(hi, m.hi_s - (ks - 1) * c.dt_s);
            if (std::isfinite(m.lo_s)) mids.push_back((m.lo_s + m.hi_s) / 2 - (ks - 0.5) * c.dt_s);
        }
        bool windows = lo <= hi && std::isfinite(lo) && std::isfinite(hi);
        p.offset_s = windows ? (lo + hi) / 2 : mids.empty() ? hi : median(mids);
        p.estimate = windows ? "edge-windows" : "median";
        p.meas_at.assign(n, 0.0);
        for (size_t i = 0; i < n; ++i) {
            if (p.partner[i] < 0) continue;
            const MeasuredEdge& m = medges[(size_t)p.partner[i]];
            // Inside the window that holds it, and not before the recording (an edge at its first sample).
            p.meas_at[i] = std::max(0.0, std::clamp(s_t[i] + p.offset_s, m.lo_s, m.hi_s));
        }
        for (size_t v = 0; v < vis.size(); ++v) {
            size_t i = vis[v];
            if (p.partner[i] >= 0) continue;
            const LayerEdge& e = edges[i];
            r.missing_edges.push_back({v, g, s_t[i], s_t[i] + p.offset_s, e.ends, e.starts,
                                       e.ends >= 0 ? layers[(size_t)e.ends].name : "",
                                       e.starts >= 0 ? layers[(size_t)e.starts].name : ""});
        }
        p.region_lo_s = gr.lo_s, p.region_hi_s = gr.hi_s;
        r.comparisons.push_back({g, p.offset_s, 0.0, 0.0, 0.0, match.matched, missing});
        pairings.push_back(std::move(p));
    }
    if (pairings.empty()) throw TraceError(first_error);
    r.offset_s = pairings[0].offset_s;
    r.offset_estimate = pairings[0].estimate;
    r.matched_edges = pairings[0].matched;
    r.extra_edges = pairings[0].extra;
    r.meas_edges = groups.size() > 1 ? groups[r.comparisons[0].frame].edges.size() : medges.size();
    if (groups.size() == 1 &&
        medges.size() - r.matched_edges - r.extra_edges >= std::max<size_t>(2, vis.size() / 2))
        r.notes.push_back(
            fmt::format("{} has {} DI1 edges outside the {} paired ones: it may hold more inferences than {} "
                        "({} compared); "
                        "with the frame pad on DI2 (high during each inference) every one is compared",
                        c.mname, medges.size() - r.matched_edges - r.extra_edges, r.matched_edges, c.sname,
                        std::max<size_t>(1, sf.size())));

    // An edge bounds rows when every comparison has it.
    std::vector<bool> usable(n, false);
    for (size_t i = 0; i < n; ++i) {
        usable[i] = visible[i];
        for (const Pairing& p : pairings)
            usable[i] = usable[i] && p.partner[i] >= 0;
    }
    auto edge_of = [&](uint64_t sample) {
        return (size_t)(std::lower_bound(edges.begin(), edges.end(), sample,
                                         [](const LayerEdge& e, uint64_t s) { return e.sample < s; }) -
                        edges.begin());
    };
    auto why_not = [&](size_t e) {
        if (visible[e]) return fmt::format("is missing in {}", c.mname);
        if (edges[e].sample >= c.simulated.rows())
            return fmt::format("is after the last sample of {}", c.sname);
        return fmt::format("is not shown by {}'s DI1 (its edges there share a sample)", c.sname);
    };
    for (size_t l = 0; l < layers.size();) {
        size_t a = edge_of(layers[l].first_sample);
        if (layers[l].end_sample == layers[l].first_sample) {
            ++l; // unresolved, said above
            continue;
        }
        if (!usable[a]) {
            r.notes.push_back(fmt::format("{} is left out: the DI1 edge at its start {}",
                                          layer_label(layers, (int)l), why_not(a)));
            ++l;
            continue;
        }
        // Merge with the following layers while the edge that ends the row is not usable and a layer touches
        // it.
        size_t last = l, b = edge_of(layers[l].end_sample);
        bool closed = usable[b];
        while (!closed && last + 1 < layers.size() &&
               layers[last + 1].first_sample == layers[last].end_sample) {
            ++last;
            b = edge_of(layers[last].end_sample);
            closed = usable[b] && layers[last].end_sample != layers[last].first_sample;
        }
        if (!closed) {
            r.notes.push_back(fmt::format("{}{} left out: the DI1 edge at the end {} and no layer follows it",
                                          layer_label(layers, (int)l),
                                          last > l ? " to " + layer_label(layers, (int)last) + " are" : " is",
                                          why_not(b)));
            l = last + 1;
            continue;
        }
        if (last > l) {
            std::string names;
            for (size_t k = l; k <= last; ++k)
                names += (k == l ? "" : k == last ? " and " : ", ") + layers[k].name;
            size_t inner = edge_of(layers[l].end_sample);
            r.notes.push_back(
                fmt::format("{} (layers {} to {}) are compared as one row: the DI1 edge between "
                            "them {}",
                            names, l, last, why_not(inner)));
        } else if (unresolved[l]) {
            l = last + 1; // both edges seen, but too short to measure: said above
            continue;
        }
        if (last > l && s_t[b] - s_t[a] < c.dt_m) { // the merged row itself is shorter than a measured sample
            r.notes.push_back(
                fmt::format("{} to {} together last {:.4g} ms, shorter than one sample of {} ({}): "
                            "not reported",
                            layer_label(layers, (int)l), layer_label(layers, (int)last),
                            (s_t[b] - s_t[a]) * 1e3, c.mname, spacing_text(c.measured.info)));
            l = last + 1;
            continue;
        }
        std::vector<double> m0, m1;
        for (const Pairing& p : pairings)
            m0.push_back(p.meas_at[a]), m1.push_back(p.meas_at[b]);
        c.add_row(l, last, s_t[a], s_t[b], m0, m1, true);
        l = last + 1;
    }

    // The spans: from the first to the last paired edge, widened by the time both traces have before and
    // after (within the measured time of the comparison).
    Spans spans;
    for (size_t k = 0; k < pairings.size(); ++k) {
        const Pairing& p = pairings[k];
        size_t i0 = 0, i1 = n - 1;
        while (p.partner[i0] < 0)
            ++i0;
        while (p.partner[i1] < 0)
            --i1;
        double lead = std::max(0.0, std::min(s_t[i0], p.meas_at[i0] - p.region_lo_s));
        double tail = std::max(0.0, std::min(c.ps.duration_s() - s_t[i1], p.region_hi_s - p.meas_at[i1]));
        spans.add(c, s_t[i0] - lead, s_t[i1] + tail, p.meas_at[i0] - lead, p.meas_at[i1] + tail,
                  &r.comparisons[k]);
    }
    spans.finish(r);
}

void align_by_xcorr(Context& c) {
    CompareResult& r = c.r;
    XcorrResult x = xcorr_offset(c.pm, c.ps);
    if (x.stages == 0 || x.evaluations == 0)
        throw TraceError(fmt::format("{} and {}: too short to align by cross-correlation: {:.4g} ms and "
                                     "{:.4g} ms of samples ({} and {} "
                                     "Sps) do not overlap by 3/4 of the shorter over two steps of {:.4g} ms "
                                     "(mark the layers with DI1, "
                                     "or record longer)",
                                     c.mname, c.sname, c.pm.duration_s() * 1e3, c.ps.duration_s() * 1e3,
                                     c.measured.info.sample_rate_Hz, c.simulated.info.sample_rate_Hz,
                                     std::max(c.dt_m, c.dt_s) * 1e3));
    r.xcorr = x;
    r.offset_s = x.offset_s;
    r.offset_estimate = "xcorr";
    double t0 = std::max(0.0, -r.offset_s), t1 = std::min(c.ps.duration_s(), c.pm.duration_s() - r.offset_s);
    r.comparisons.push_back({0, r.offset_s, 0, 0, 0, 0, 0});
    Spans spans;
    spans.add(c, t0, t1, t0 + r.offset_s, t1 + r.offset_s, &r.comparisons[0]);
    spans.finish(r);
    for (size_t l = 0; l < c.layers.size(); ++l) {
        double a = (double)c.layers[l].first_sample * c.dt_s, b = (double)c.layers[l].end_sample * c.dt_s;
        if (a < t0 || b > t1) {
            r.notes.push_back(fmt::format("{} is left out: it lies outside {} at the offset found",
                                          layer_label(c.layers, (int)l), c.mname));
            continue;
        }
        if (b - a < c.dt_m || b == a) {
            r.unresolved.push_back({l, c.layers[l].name,
                                    fmt::format("{:.4g} ms, shorter than one sample of {} ({})",
                                                (b - a) * 1e3, b == a ? c.sname : c.mname,
                                                spacing_text(b == a ? c.simulated.info : c.measured.info))});
            continue;
        }
        c.add_row(l, l, a, b, {a + r.offset_s}, {b + r.offset_s}, false);
    }
}

/// The warnings of an implausible comparison: a gain far from 1, different supplies, no common structure.
void plausibility(Context& c, const std::vector<Domain>& dm, const std::vector<Domain>& ds) {
    CompareResult& r = c.r;
    if (!std::isfinite(r.gain) || r.gain <= 0 || r.gain > kPlausibleGainFactor ||
        r.gain < 1 / kPlausibleGainFactor)
        r.warnings.push_back(
            fmt::format("gain {:.4g}: {} and {} differ by more than a factor of {:g} in energy; are they the "
                        "same network "
                        "at the same operating point, and the same channels (1 = FC/SoC, 2 = cluster)?",
                        r.gain, c.mname, c.sname, kPlausibleGainFactor));
    for (size_t d = 0; d < ds.size(); ++d) {
        if (ds[d].voltage < 0 || dm[d].voltage < 0) continue;
        double vm = channel_mean(c.measured, dm[d].voltage), vs = channel_mean(c.simulated, ds[d].voltage);
        if (vm <= 0 || vs <= 0 || std::fabs(vm - vs) > kSupplyTolerance * std::fabs(vs))
            r.warnings.push_back(fmt::format(
                "supply of {} (V{}): {:.4g} V in {}, {:.4g} V in {}: not the same operating point{}",
                ds[d].label, d == 0 && ds[d].label == "fc" ? 1 : 2, vm, c.mname, vs, c.sname,
                vm <= 0 ? " (a voltage at or below 0 V: is the input connected?)" : ""));
    }
    if (r.xcorr) {
        // The best of N offsets over n independent windows: noise alone reaches about sqrt(2 ln N / n).
        double n = std::min(c.pm.duration_s(), c.ps.duration_s()) / std::max(r.xcorr->coarse_step_s, 1e-12);
        double chance =
            std::sqrt(2 * std::log(std::max<double>(2, (double)r.xcorr->evaluations)) / std::max(n, 1.0));
        double needed = std::max(kPlausibleCorrelation, std::min(0.95, kChanceMargin * chance));
        if (r.xcorr->correlation < needed)
            r.warnings.push_back(fmt::format("cross-correlation {:.4f} at the best of {} offsets: the two "
                                             "power traces have no common structure "
                                             "(chance alone reaches about {:.2f} over {:.0f} windows; at "
                                             "least {:.2f} is needed); the offset "
                                             "found, and every number after it, may mean nothing",
                                             r.xcorr->correlation, r.xcorr->evaluations, chance, n, needed));
    }
}

} // namespace

CompareResult compare_traces(const Trace& measured, const Trace& simulated, const std::string& mname,
                             const std::string& sname, const CompareOptions& options) {
    CompareResult r;
    std::vector<Domain> dm = find_domains(measured.info), ds = find_domains(simulated.info), cm, cs;
    for (const Domain& s : ds)
        for (const Domain& m : dm)
            if (s.label == m.label) cs.push_back(s), cm.push_back(m), r.domains.push_back(s.label);
    if (cs.empty())
        throw TraceError(
            fmt::format("{} and {}: no domain in common: {} has {}; {} has {} (domain 1 = fc/SoC, 2 "
                        "= cl/cluster: a current I<n>L/I<n>H or I<n>, and V<n> for power)",
                        mname, sname, mname, describe(dm), sname, describe(ds)));
    for (size_t d = 0; d < cs.size(); ++d)
        r.power = r.power && cs[d].has_power() && cm[d].has_power();
    if (!measured.rows()) throw TraceError(mname + ": no samples");
    if (!simulated.rows()) throw TraceError(sname + ": no samples");

    PowerIntegral pm(measured, cm, r.power), ps(simulated, cs, r.power);
    // The simulated trace's convention: its comment's, else --markers, else toggle if two layers touch
    // (impossible with layers = the high intervals of DI1), else level.
    std::optional<MarkerConvention> sim_conv = comment_convention(simulated.info.comment);
    if (!sim_conv) sim_conv = options.markers;
    std::vector<Marker> layers = markers_of(simulated, sim_conv);
    if (!sim_conv) {
        sim_conv = MarkerConvention::Level;
        for (size_t l = 1; l < layers.size(); ++l)
            if (layers[l].first_sample == layers[l - 1].end_sample) sim_conv = MarkerConvention::Toggle;
    }
    if (!layers.empty() && std::all_of(layers.begin(), layers.end(),
                                       [](const Marker& m) { return m.first_sample == m.end_sample; }))
        throw TraceError(
            fmt::format("{}: none of its {} layers can be resolved: each is shorter than one sample "
                        "({}), so its DI1 marks none; simulate at a higher --sample-rate",
                        sname, layers.size(), spacing_text(simulated.info)));
    // The measured trace's: its comment's, else --markers, else the simulated one's.
    MarkerConvention meas_conv =
        comment_convention(measured.info.comment).value_or(options.markers.value_or(*sim_conv));
    bool toggle = *sim_conv == MarkerConvention::Toggle;
    r.sim_markers = convention_name(*sim_conv), r.meas_markers = convention_name(meas_conv);
    bool merging = meas_conv == MarkerConvention::Level && toggle;
    std::vector<uint64_t> raw =
        di1_edges(measured, meas_conv == MarkerConvention::Toggle && has_frames(measured));
    std::vector<MeasuredEdge> medges =
        measured_edges(measured, raw, merging, starts_at_reset(measured), level_at_end(measured));
    r.meas_edges = medges.size();
    Context c{layers,
              pm,
              ps,
              measured,
              simulated,
              measured.info.sample_period_s(),
              simulated.info.sample_period_s(),
              mname,
              sname,
              r};
    if (merging)
        r.notes.push_back(
            fmt::format("{} marks layers by level (DI1 high during each) and {} by toggles: a low "
                        "interval of at most {} samples between two layers is their boundary",
                        mname, sname, kLevelGapSamples));
    if (!layers.empty() && !medges.empty()) {
        r.method = "di1";
        align_on_edges(c, medges, toggle, merging);
    } else {
        r.method = "xcorr";
        r.sim_edges = layer_edges(layers, toggle).size();
        r.notes.push_back(layers.empty()
                              ? sname + " marks no layers: aligned by cross-correlation of the total "
                                        "power, and only the span is compared"
                              : mname + " has no DI1 edges: aligned by cross-correlation of the total "
                                        "power; the measured durations are the simulated ones");
        align_by_xcorr(c);
    }
    // Notes for the layers not reported: one per name, with the count when it repeats.
    std::vector<std::pair<std::string, size_t>> seen;
    for (const UnresolvedLayer& u : r.unresolved) {
        auto it = std::find_if(seen.begin(), seen.end(), [&](auto& p) { return p.first == u.name; });
        if (it != seen.end()) {
            ++it->second;
            continue;
        }
        seen.push_back({u.name, 1});
    }
    for (const auto& [name, count] : seen) {
        auto u =
            std::find_if(r.unresolved.begin(), r.unresolved.end(), [&](auto& x) { return x.name == name; });
        r.notes.push_back(
            fmt::format("{} (layer {}{}) cannot be resolved, so it is not reported: {}", name, u->layer,
                        count > 1 ? fmt::format(" and {} more of that name", count - 1) : "", u->reason));
    }
    plausibility(c, cm, cs);

    LayerComparison& t = r.totals;
    t.name = "total";
    t.meas_duration_s = r.method == "di1" ? std::optional<double>(0.0) : std::nullopt;
    t.sim_domain_J.assign(cs.size(), 0.0), t.meas_domain_J.assign(cs.size(), 0.0);
    for (const LayerComparison& row : r.layers) {
        t.sim_duration_s += row.sim_duration_s;
        if (t.meas_duration_s) *t.meas_duration_s += *row.meas_duration_s;
        t.sim_energy_J += row.sim_energy_J, t.meas_energy_J += row.meas_energy_J;
        for (size_t d = 0; d < cs.size(); ++d)
            t.sim_domain_J[d] += row.sim_domain_J[d], t.meas_domain_J[d] += row.meas_domain_J[d];
        t.sim_layers.insert(t.sim_layers.end(), row.sim_layers.begin(), row.sim_layers.end());
    }
    return r;
}

} // namespace gap8::trace
