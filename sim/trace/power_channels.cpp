// Merged currents, power per domain and layer markers from DI1.
#include "sim/trace/power_channels.h"

#include <cmath>

#include <fmt/format.h>

namespace gap8::trace {

std::vector<Domain> find_domains(const TraceInfo& info) {
    std::vector<Domain> out;
    for (int n = 1; n <= 2; ++n) {
        std::string s = std::to_string(n);
        Domain d{n == 1 ? "fc" : "cl"};
        d.voltage = info.find("V" + s);
        d.low = info.find("I" + s + "L");
        d.high = info.find("I" + s + "H");
        if (d.high < 0) d.high = info.find("I" + s);
        if (d.low >= 0 && info.channels[d.low].link != kNoLink) d.valid = info.channels[d.low].link;
        if (d.has_current()) out.push_back(d);
    }
    return out;
}

double si_value(const TraceInfo& info, std::span<const int64_t> row, int k) {
    return (double)row[k] * std::pow(10.0, info.channels[k].scale);
}

double current_A(const TraceInfo& info, const Domain& d, std::span<const int64_t> row) {
    if (d.low >= 0 && (d.high < 0 || (d.valid >= 0 && row[d.valid]))) return si_value(info, row, d.low);
    if (d.high >= 0) return si_value(info, row, d.high);
    return si_value(info, row, d.low);
}

double power_W(const TraceInfo& info, const Domain& d, std::span<const int64_t> row) {
    if (d.voltage < 0) return 0.0;
    return si_value(info, row, d.voltage) * current_A(info, d, row);
}

std::vector<std::string> marker_names(const std::string& comment) {
    std::vector<std::string> names;
    size_t at = comment.find("layers=");
    if (at == std::string::npos) return names;
    at += 7;
    size_t end = comment.find(';', at);
    std::string list = comment.substr(at, end == std::string::npos ? std::string::npos : end - at);
    size_t start = 0;
    while (start <= list.size()) {
        size_t comma = list.find(',', start);
        if (comma == std::string::npos) comma = list.size();
        if (comma > start) names.push_back(list.substr(start, comma - start));
        start = comma + 1;
    }
    return names;
}

const char* convention_name(MarkerConvention c) { return c == MarkerConvention::Toggle ? "toggle" : "level"; }

MarkerConvention parse_convention(const std::string& text) {
    if (text == "toggle") return MarkerConvention::Toggle;
    if (text == "level") return MarkerConvention::Level;
    throw TraceError("--markers " + text + ": toggle or level");
}

namespace {

/// The text of the comment's markers= field, up to a ';' or the end ("" when there is none).
std::string markers_field(const std::string& comment) {
    size_t at = comment.find("markers=");
    if (at == std::string::npos) return "";
    at += 8;
    return comment.substr(at, std::min(comment.find(';', at), comment.size()) - at);
}

} // namespace

std::optional<MarkerConvention> comment_convention(const std::string& comment) {
    std::string f = markers_field(comment);
    std::string name = f.substr(0, f.find(','));
    if (name == "toggle") return MarkerConvention::Toggle;
    if (name == "level") return MarkerConvention::Level;
    return std::nullopt;
}

bool toggle_markers(const std::string& comment) {
    return comment_convention(comment) == MarkerConvention::Toggle;
}

EdgeGroups edge_groups(const std::string& comment) {
    EdgeGroups g;
    std::string f = markers_field(comment);
    size_t at = f.find(",groups=");
    if (at == std::string::npos) return g;
    std::string list = f.substr(at + 8);
    if (list == "overflow") {
        g.complete = false;
        return g;
    }
    for (size_t start = 0; start < list.size();) {
        size_t comma = std::min(list.find(',', start), list.size());
        std::string item = list.substr(start, comma - start);
        size_t colon = item.find(':');
        uint64_t sample = 0, count = 0;
        bool ok = colon != std::string::npos && colon > 0 && colon + 1 < item.size();
        for (size_t i = 0; ok && i < item.size(); ++i) {
            if (i == colon) continue;
            if (item[i] < '0' || item[i] > '9') {
                ok = false;
                break;
            }
            uint64_t& v = i < colon ? sample : count;
            if (v > UINT64_MAX / 10 - 9)
                ok = false;
            else
                v = v * 10 + uint64_t(item[i] - '0');
        }
        if (!ok || count < 2 || count > UINT32_MAX) {
            g.complete = false; // a field we cannot read: trust DI1 alone there
        } else {
            g.count[sample] = (uint32_t)count;
        }
        start = comma + 1;
    }
    return g;
}

std::string edge_groups_field(const std::vector<Marker>& layers, size_t per_frame) {
    std::vector<uint64_t> edges; // every boundary, in order
    for (size_t i = 0; i < layers.size(); ++i) {
        if (per_frame == 0 || i % per_frame == 0) edges.push_back(layers[i].first_sample);
        edges.push_back(layers[i].end_sample);
    }
    std::string out;
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        while (j < edges.size() && edges[j] == edges[i])
            ++j;
        if (j - i >= 2) out += fmt::format("{}{}:{}", out.empty() ? "" : ",", edges[i], j - i);
        if (out.size() > kMaxGroupsChars) return "groups=overflow";
        i = j;
    }
    return out.empty() ? out : "groups=" + out;
}

MarkerConvention convention_of(const TraceInfo& info, std::optional<MarkerConvention> fallback) {
    return comment_convention(info.comment).value_or(fallback.value_or(MarkerConvention::Level));
}

MarkerTracker::MarkerTracker(const TraceInfo& info, std::optional<MarkerConvention> fallback)
    : di1_(info.find("DI1")), di2_(info.find("DI2")),
      toggle_(convention_of(info, fallback) == MarkerConvention::Toggle), groups_(edge_groups(info.comment)),
      names_(marker_names(info.comment)), run_(info.comment.starts_with("gap8sim run")) {}

void MarkerTracker::add_row(std::span<const int64_t> row) {
    bool level = di1_ >= 0 && row[di1_] != 0;
    if (toggle_)
        add_toggle_row(level, di2_ >= 0 && row[di2_] != 0);
    else
        add_high_row(level);
    ++sample_;
}

void MarkerTracker::add_high_row(bool high) {
    if (high && !high_) {
        size_t n = markers_.size();
        markers_.push_back({n < names_.size() ? names_[n] : std::string("L").append(std::to_string(n + 1)),
                            sample_, sample_});
        current_ = markers_.back().name;
    } else if (!high && high_) {
        markers_.back().end_sample = sample_;
        current_.clear();
    }
    high_ = high;
}

std::string MarkerTracker::layer_name(size_t index_in_frame) const {
    if (index_in_frame < names_.size()) return names_[index_in_frame];
    return std::string("L").append(std::to_string(markers_.size() + 1)); // not "L" + ...: GCC 12 -Wrestrict
}

void MarkerTracker::add_toggle_row(bool level, bool frame) {
    if (frame && !gated_) {
        // The trace has frames: edges before the first one were outside every frame and do not count.
        gated_ = true;
        markers_.clear();
        open_ = false;
        current_.clear();
        frame_layers_ = 0;
    }
    // Boundaries at this sample: the comment's count where it lists the sample, else DI1's edge.
    uint32_t edges = level != prev_level_;
    if (auto g = groups_.count.find(sample_); g != groups_.count.end()) edges = g->second;
    if (!gated_) {
        for (uint32_t e = 0; e < edges; ++e)
            boundary();
    } else {
        if (frame && !prev_frame_) frame_layers_ = 0;
        if (frame || prev_frame_)
            for (uint32_t e = 0; e < edges; ++e)
                boundary();
        if (!frame && prev_frame_) {
            if (open_) markers_.pop_back(); // no edge closed it inside the frame
            open_ = false;
            current_.clear();
            frame_layers_ = 0;
        }
    }
    prev_level_ = level;
    prev_frame_ = frame;
}

void MarkerTracker::boundary() {
    size_t n = names_.size();
    if (open_) {
        markers_.back().end_sample = sample_;
        open_ = false;
        ++frame_layers_;
    } else if (gated_ && n && frame_layers_ >= n) {
        if (run_) {
            // A run's frame has exactly N + 1 edges: the next one opens the next frame (the frame pad fell
            // and rose again inside one sample window, so DI2 shows one frame for both).
            frame_layers_ = 0;
        } else {
            // More edges in the frame than names + 1: the interval since the last edge is an extra layer.
            markers_.push_back({layer_name(frame_layers_), last_edge_, sample_});
            ++frame_layers_;
        }
    }
    last_edge_ = sample_;
    current_.clear();
    if (n && frame_layers_ >= n) {
        if (!gated_) frame_layers_ = 0; // N + 1 edges make a frame: the next edge opens the next one
        return;
    }
    markers_.push_back({layer_name(frame_layers_), sample_, sample_});
    open_ = true;
    current_ = markers_.back().name;
}

std::vector<Marker> MarkerTracker::finish() {
    if (toggle_) {
        // Open at the end: a frame (or an edge group) cut short keeps its layer up to the end; after the
        // last edge of a trace without frames or names, there is no layer (N + 1 edges make N layers).
        if (open_ && !(gated_ ? prev_frame_ : !names_.empty()))
            markers_.pop_back();
        else if (open_)
            markers_.back().end_sample = sample_;
        open_ = false;
        return markers_;
    }
    if (high_) markers_.back().end_sample = sample_;
    high_ = false;
    return markers_;
}

std::vector<Marker> markers_of(const Trace& trace, std::optional<MarkerConvention> fallback) {
    if (!trace.markers.empty()) return trace.markers;
    MarkerTracker tracker(trace.info, fallback);
    for (size_t i = 0; i < trace.rows(); ++i)
        tracker.add_row(trace.row(i));
    return tracker.finish();
}

} // namespace gap8::trace
