#include "kernels/run/markers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sim/tracing/marker_resolution.h"

namespace gap8::run {

namespace {

/// The cycles of `clock` between two edges, rounded: the domain's cycles in the interval, at the frequency
/// (or frequencies) in effect in it.
uint64_t cycles_between(TimePs t0, TimePs t1, const ClockDomain& clock) {
    return uint64_t(std::llround(clock.cycles_between(t0, t1)));
}

} // namespace

MarkerLog::MarkerLog(Gap8Soc& soc, int layers, uint32_t layer_pad, uint32_t frame_pad)
    : soc_(soc), layers_(layers), layer_pad_(layer_pad), frame_pad_(frame_pad),
      cores_(int(soc.params().cluster.cores)) {
    const ActivityRegistry& reg = soc.activity();
    using U = ActivityUnit;
    auto add = [&](auto handle) {
        counters_.push_back(handle.ref());
        return counters_.size() - 1;
    };
    core_base_ = counters_.size();
    for (int c = 0; c < cores_; ++c) {
        const std::string core = fmt::format("cluster/core{}/", c);
        for (const char* path : {"state/running", "state/stalled", "state/asleep", "region/im2col",
                                 "region/matmul", "region/dma_wait", "region/l3_wait"})
            add(reg.bind<U::Cycles>(core + path));
    }
    dma_in_ = add(reg.bind<U::Bytes>("cluster/dma/bytes_to_l1"));
    dma_out_ = add(reg.bind<U::Bytes>("cluster/dma/bytes_from_l1"));
    l3_bytes_ = add(reg.bind<U::Bytes>("udma/hyper/rx_bytes"));
    fc_asleep_ = add(reg.bind<U::Cycles>("fc/state/asleep"));
    soc_busy_ = add(reg.bind<U::Cycles>("cluster/soc_bridge/busy_soc_cycles"));
    dma_queue_wait_ = add(reg.bind<U::Cycles>("cluster/dma/queue_wait_cycles"));
    soc.gpio().set_observer([this](const Gpio::Change& change) {
        const uint32_t flipped = change.padout ^ padout_;
        padout_ = change.padout;
        if (flipped & (1u << frame_pad_)) {
            frame_edges_.push_back(take(change.time_ps));
            if (frame_edges_.size() % 2 == 0 && frame_end_) frame_end_(int(frame_edges_.size() / 2) - 1);
        }
        if (flipped & (1u << layer_pad_)) {
            layer_edges_.push_back(take(change.time_ps));
            const int edge = int(layer_edges_.size()) - 1, per_frame = layers_ + 1;
            const int frame = edge / per_frame, k = edge % per_frame;
            if (k > 0 && layer_end_) layer_end_(frame, k - 1);
        }
    });
}

MarkerLog::Snapshot MarkerLog::take(TimePs at) const {
    Snapshot s;
    s.time_ps = at;
    s.values.reserve(counters_.size());
    for (const CounterRef& c : counters_)
        s.values.push_back(c.read(at));
    if (power_) s.power = power_->snapshot(at);
    return s;
}

std::vector<TimePs> MarkerLog::layer_edge_times() const {
    std::vector<TimePs> t;
    for (const Snapshot& s : layer_edges_)
        t.push_back(s.time_ps);
    return t;
}

std::vector<TimePs> MarkerLog::frame_edge_times() const {
    std::vector<TimePs> t;
    for (const Snapshot& s : frame_edges_)
        t.push_back(s.time_ps);
    return t;
}

void MarkerLog::fill(NetworkRunResult& r, const net::Network& net, const deploy::DeployImage& img) const {
    const int per_frame = layers_ + 1;
    if (layer_edges_.size() % size_t(per_frame) != 0 || layer_edges_.empty())
        throw std::runtime_error(
            fmt::format("the runner toggled the layer pad {} times; {} per inference expected",
                        layer_edges_.size(), per_frame));
    const int frames = int(layer_edges_.size()) / per_frame;
    if (frame_edges_.size() != 2 * size_t(frames))
        throw std::runtime_error(fmt::format("the runner toggled the frame pad {} times; {} expected",
                                             frame_edges_.size(), 2 * frames));
    r.setup_ps = frame_edges_[0].time_ps;
    r.offload_ps = layer_edges_[0].time_ps - frame_edges_[0].time_ps;
    fill_frames(r, net, img, frames);
}

void MarkerLog::fill_finished(NetworkRunResult& r, const net::Network& net,
                              const deploy::DeployImage& img) const {
    const size_t per_frame = size_t(layers_) + 1;
    // A frame finished when the FC lowered the frame pad after it (its second frame edge), which comes after
    // the frame's last layer marker; a frame cut in the middle has neither.
    const size_t frames = std::min(layer_edges_.size() / per_frame, frame_edges_.size() / 2);
    r.setup_ps.reset();
    r.offload_ps.reset();
    if (!frame_edges_.empty()) r.setup_ps = frame_edges_[0].time_ps;
    if (!frame_edges_.empty() && !layer_edges_.empty())
        r.offload_ps = layer_edges_[0].time_ps - frame_edges_[0].time_ps;
    fill_frames(r, net, img, int(frames));
}

void MarkerLog::fill_frames(NetworkRunResult& r, const net::Network& net, const deploy::DeployImage& img,
                            int frames) const {
    const int per_frame = layers_ + 1;
    const ClockDomain &fc_clock = soc_.fc_domain(), &cl_clock = soc_.cluster().domain();
    r.frames.clear();
    for (int f = 0; f < frames; ++f) {
        FrameResult fr;
        const Snapshot& first = layer_edges_[size_t(f * per_frame)];
        const Snapshot& last = layer_edges_[size_t(f * per_frame + layers_)];
        fr.start_ps = first.time_ps;
        fr.end_ps = last.time_ps;
        fr.cluster_cycles = cycles_between(fr.start_ps, fr.end_ps, cl_clock);
        fr.fc_cycles = cycles_between(fr.start_ps, fr.end_ps, fc_clock);
        if (power_) fr.energy_parts = power_->breakdown(first.power, last.power);
        for (int i = 0; i < layers_; ++i) {
            const Snapshot& a = layer_edges_[size_t(f * per_frame + i)];
            const Snapshot& b = layer_edges_[size_t(f * per_frame + i + 1)];
            const net::Layer& l = net.layers[size_t(i)];
            LayerStats s;
            s.index = i;
            s.name = l.name;
            s.dory_name = l.dory_name;
            s.kernel = img.kernels[size_t(i)];
            s.tiles = img.tiles[size_t(i)];
            s.macs = l.macs();
            s.start_ps = a.time_ps;
            s.end_ps = b.time_ps;
            s.cluster_cycles = cycles_between(a.time_ps, b.time_ps, cl_clock);
            s.fc_cycles = cycles_between(a.time_ps, b.time_ps, fc_clock);
            const uint64_t fc_asleep = delta(a, b, fc_asleep_);
            s.fc_awake_cycles = s.fc_cycles > fc_asleep ? s.fc_cycles - fc_asleep : 0;
            s.dma_in_bytes = delta(a, b, dma_in_);
            s.dma_out_bytes = delta(a, b, dma_out_);
            s.l3_bytes = delta(a, b, l3_bytes_);
            s.soc_busy_cycles = delta(a, b, soc_busy_);
            s.dma_queue_wait_cycles = delta(a, b, dma_queue_wait_);
            for (int c = 0; c < cores_; ++c) {
                const size_t base = core_base_ + size_t(c) * kPerCore;
                s.cores.push_back({delta(a, b, base), delta(a, b, base + 1), delta(a, b, base + 2)});
                s.im2col_cycles += delta(a, b, base + 3);
                s.matmul_cycles += delta(a, b, base + 4);
                s.dma_wait_cycles += delta(a, b, base + 5);
                if (c == 0) s.l3_wait_cycles = delta(a, b, base + 6);
            }
            if (power_) s.energy = power_->energy(a.power, b.power);
            fr.energy += s.energy;
            fr.layers.push_back(std::move(s));
        }
        r.frames.push_back(std::move(fr));
    }
}

std::string marker_resolution_warning(const NetworkRunResult& r, uint32_t sample_rate_Hz) {
    std::vector<std::vector<trace::TimedLayer>> frames;
    for (const FrameResult& f : r.frames) {
        frames.emplace_back();
        for (const LayerStats& l : f.layers)
            frames.back().push_back({l.name, (uint64_t)l.start_ps, (uint64_t)l.end_ps});
    }
    return trace::marker_resolution_warning(trace::marker_resolution(frames, sample_rate_Hz), sample_rate_Hz);
}

} // namespace gap8::run
