#include "sim/trace/edge_match.h"

#include <algorithm>
#include <limits>
#include <map>

#include <fmt/format.h>

namespace gap8::trace {

namespace {
constexpr double kMissingCost = 10;     ///< a simulated edge without a partner
constexpr double kExtraCost = 10;       ///< a measured edge skipped between two pairs
constexpr int kMaxSkip = 4;             ///< consecutive edges skipped on either side within one step
constexpr double kRelativeSlack = 0.25; ///< the interval mismatch that costs 1 (with the quantisation)
constexpr double kMaxCells = 4e6;       ///< sim x meas edges the pairing table may hold (~100 MB)
} // namespace

bool has_frames(const Trace& trace) {
    int di2 = trace.info.find("DI2");
    if (di2 < 0) return false;
    for (size_t r = 0; r < trace.rows(); ++r)
        if (trace.row(r)[di2]) return true;
    return false;
}

std::vector<std::pair<uint64_t, uint64_t>> frame_intervals(const Trace& trace) {
    std::vector<std::pair<uint64_t, uint64_t>> out;
    int di2 = trace.info.find("DI2");
    if (di2 < 0) return out;
    bool high = false;
    for (size_t r = 0; r < trace.rows(); ++r) {
        bool now = trace.row(r)[di2] != 0;
        if (now && !high) out.push_back({r, r});
        if (!now && high) out.back().second = r;
        high = now;
    }
    if (high) out.back().second = trace.rows();
    return out;
}

std::vector<uint64_t> di1_edges(const Trace& trace, bool frames) {
    std::vector<uint64_t> edges;
    int di1 = trace.info.find("DI1"), di2 = trace.info.find("DI2");
    if (di1 < 0) return edges;
    for (size_t r = 0; r < trace.rows(); ++r) {
        bool before = r > 0 && trace.row(r - 1)[di1] != 0;
        if ((trace.row(r)[di1] != 0) == before) continue;
        if (frames && di2 >= 0 && !trace.row(r)[di2] && !(r > 0 && trace.row(r - 1)[di2])) continue;
        edges.push_back(r);
    }
    return edges;
}

std::vector<MeasuredEdge> measured_edges(const Trace& trace, const std::vector<uint64_t>& di1,
                                         bool merge_low_gaps, bool starts_at_reset, bool level_at_end) {
    const double dt = trace.info.sample_period_s();
    const int ch = trace.info.find("DI1");
    std::vector<MeasuredEdge> out;
    for (size_t i = 0; i < di1.size(); ++i) {
        uint64_t k = di1[i];
        const double sh = level_at_end ? 1.0 : 0.0;
        MeasuredEdge e{k, ((double)k - 1 + sh) * dt, ((double)k + sh) * dt, ((double)k + sh) * dt};
        if (k == 0 && !starts_at_reset) e.lo_s = -std::numeric_limits<double>::infinity();
        bool falling = ch >= 0 && trace.row(k)[ch] == 0;
        if (merge_low_gaps && falling && i + 1 < di1.size() && di1[i + 1] - k <= kLevelGapSamples) {
            uint64_t r = di1[i + 1];
            e = {r,
                 ((double)k - 1 + sh) * dt,
                 ((double)r + sh) * dt,
                 (((double)k + (double)r) / 2 + sh) * dt,
                 k,
                 true};
            ++i;
        }
        out.push_back(e);
    }
    return out;
}

std::vector<LayerEdge> layer_edges(const std::vector<Marker>& layers, bool free_gaps) {
    std::map<uint64_t, LayerEdge> at;
    for (size_t i = 0; i < layers.size(); ++i) {
        const Marker& m = layers[i];
        LayerEdge& s = at[m.first_sample];
        s.sample = m.first_sample;
        if (m.end_sample == m.first_sample) {
            s.empty.push_back((int)i);
            continue;
        }
        s.starts = (int)i;
        LayerEdge& e = at[m.end_sample];
        e.sample = m.end_sample, e.ends = (int)i;
    }
    std::vector<LayerEdge> edges;
    for (auto& [sample, e] : at)
        edges.push_back(e);
    // Layers are in time order and do not overlap: the interval after an edge is a layer's iff one starts
    // there.
    for (size_t k = 1; k < edges.size(); ++k)
        edges[k].free_before = free_gaps && edges[k - 1].starts < 0;
    return edges;
}

EdgeMatch match_edges(const std::vector<double>& s, const std::vector<bool>& free_before,
                      const std::vector<double>& m, double q) {
    const size_t ns = s.size(), nm = m.size();
    EdgeMatch out;
    out.partner.assign(ns, -1);
    if (!ns || !nm) return out;
    if ((double)ns * (double)nm > kMaxCells)
        throw TraceError(
            fmt::format("too many DI1 edges to pair: {} simulated x {} measured > {:g}", ns, nm, kMaxCells));
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> cost(ns * nm, inf);
    std::vector<int64_t> back(ns * nm, -1);
    for (size_t i = 0; i < ns; ++i) {
        for (size_t j = 0; j < nm; ++j) {
            double best = (double)i * kMissingCost; // the first pair: the edges before i are missing
            int64_t from = -1;
            bool free = false;
            for (int di = 1; di <= kMaxSkip + 1 && (size_t)di <= i; ++di) {
                size_t pi = i - (size_t)di;
                free = free || free_before[pi + 1];
                double ds = s[i] - s[pi];
                for (int dj = 1; dj <= kMaxSkip + 1 && (size_t)dj <= j; ++dj) {
                    size_t pj = j - (size_t)dj;
                    double prev = cost[pi * nm + pj];
                    if (prev == inf) continue;
                    double dm = m[j] - m[pj], step = 0;
                    if (!free) {
                        if (dm < ds / 2 - q || dm > 2 * ds + q) continue;
                        double r = (dm - ds) / (kRelativeSlack * ds + q);
                        step = r * r;
                    }
                    double c = prev + step + (di - 1) * kMissingCost + (dj - 1) * kExtraCost;
                    if (c < best) best = c, from = (int64_t)(pi * nm + pj);
                }
            }
            cost[i * nm + j] = best;
            back[i * nm + j] = from;
        }
    }
    double best = inf;
    int64_t end = -1;
    for (size_t i = 0; i < ns; ++i)
        for (size_t j = 0; j < nm; ++j) {
            double c = cost[i * nm + j] + (double)(ns - 1 - i) * kMissingCost;
            if (c < best) best = c, end = (int64_t)(i * nm + j);
        }
    out.cost = best;
    size_t first_j = nm, last_j = 0;
    for (int64_t at = end; at >= 0; at = back[(size_t)at]) {
        size_t i = (size_t)at / nm, j = (size_t)at % nm;
        out.partner[i] = (int)j;
        ++out.matched;
        first_j = std::min(first_j, j), last_j = std::max(last_j, j);
    }
    out.extra = out.matched ? last_j - first_j + 1 - out.matched : 0;
    return out;
}

} // namespace gap8::trace
