#include "sim/timeline/timeline.h"

#include <stdexcept>

#include <fmt/format.h>

#include "platform/gap8/elf_code_regions.h"

namespace gap8::timeline {

namespace {

struct GroupName {
    const char* name;
    uint32_t bit;
};
constexpr GroupName kGroups[] = {
    {"state", kState},       {"pc", kPc},           {"dma", kDma},    {"tcdm", kTcdm},
    {"barriers", kBarriers}, {"markers", kMarkers}, {"power", kPower}};

std::vector<profile::FunctionRange> ranges_of(const loader::ElfImage& image) {
    std::vector<profile::FunctionRange> v;
    for (const CodeFunction& f : code_functions(image))
        v.push_back({f.name, f.lo, f.hi});
    return v;
}

constexpr uint32_t kLayerPad = 0, kFramePad = 1; // as the runner drives them (kernels/run/markers.h)

} // namespace

std::string vcd_group_names() {
    std::string s;
    for (const GroupName& g : kGroups)
        s += fmt::format("{}{}", s.empty() ? "" : ",", g.name);
    return s;
}

uint32_t parse_vcd_groups(std::string_view list) {
    uint32_t mask = 0;
    std::size_t pos = 0;
    while (pos <= list.size()) {
        std::size_t end = list.find(',', pos);
        if (end == std::string_view::npos) end = list.size();
        const std::string_view name = list.substr(pos, end - pos);
        bool known = name == "all";
        if (known) mask |= kAllGroups;
        for (const GroupName& g : kGroups)
            if (name == g.name) mask |= g.bit, known = true;
        if (!known)
            throw std::invalid_argument(
                fmt::format("unknown VCD signal group \"{}\" (known: all,{})", name, vcd_group_names()));
        pos = end + 1;
    }
    return mask;
}

Timeline::Timeline(Gap8Soc& soc, const loader::ElfImage& image, const power::PowerModel* power,
                   const TimelineOptions& o)
    : soc_(soc), power_(power), functions_(ranges_of(image)), groups_(o.vcd_groups),
      period_ps_(o.sample_period_ps), min_span_ps_(o.min_call_span_ps) {
    if (!power_) groups_ &= ~uint32_t(kPower);
    const uint32_t n_dma = Mchan::kClusterChannels + 1;
    dma_.resize(n_dma);
    if (o.vcd) {
        vcd_ = std::make_unique<VcdWriter>(o.vcd, o.version);
        declare_vcd(o);
    }
    if (o.json) {
        json_ = std::make_unique<TraceEventWriter>(o.json, "gap8sim " + image.path);
    }
    cores_traced_ = json_ || (vcd_ && (groups_ & (kState | kPc)));
    // The cores: the FC, then the cluster's, each with its signals (declared above) and its track.
    std::vector<const CoreProbe*> probes = {&soc.fc_probe()};
    for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
        probes.push_back(&soc.cluster().probe(i));
    std::vector<uint32_t> tids(probes.size(), 0);
    if (json_) {
        tids[0] = json_->add_track("fc");
        for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
            tids[i + 1] = json_->add_track(soc.cluster().core(i).name());
        declare_tracks();
    }
    for (std::size_t i = 0; i < probes.size(); ++i) {
        CoreTimeline::VcdSignals v;
        if (vcd_ && (groups_ & (kState | kPc))) {
            v = core_vcd_[i];
        }
        cores_.push_back(std::make_unique<CoreTimeline>(
            *probes[i], functions_, v, CoreTimeline::Track{json_.get(), tids[i], min_span_ps_}));
    }
    for (uint32_t b = 0; b < soc.cluster().tcdm().banks(); ++b)
        bank_conflicts_.push_back(soc.activity().bind(fmt::format("cluster/tcdm/bank{}/conflicts", b)));
}

void Timeline::declare_vcd(const TimelineOptions&) {
    VcdWriter& v = *vcd_;
    const bool core_signals = groups_ & (kState | kPc);
    auto core_scope = [&](const std::string& name) {
        CoreTimeline::VcdSignals s;
        s.vcd = &v;
        s.state = groups_ & kState;
        s.pc = groups_ & kPc;
        v.begin_scope(name);
        if (s.state) {
            s.state_id = v.add_wire("state", 2);
            s.stall_id = v.add_wire("stall", 4);
        }
        if (s.pc) s.pc_id = v.add_wire("pc", 32);
        v.end_scope();
        core_vcd_.push_back(s);
    };
    v.begin_scope("gap8");
    if (core_signals) core_scope("fc");
    v.begin_scope("cluster");
    if (core_signals)
        for (uint32_t i = 0; i < soc_.cluster().cores(); ++i)
            core_scope(soc_.cluster().core(i).name());
    if (groups_ & kDma) {
        v.begin_scope("dma");
        for (uint32_t c = 0; c < dma_.size(); ++c) {
            v.begin_scope(c == Mchan::kFcChannel ? std::string("fc") : fmt::format("ch{}", c));
            dma_[c].busy_id = v.add_wire("busy", 1);
            dma_[c].bytes_id = v.add_wire("bytes", 32);
            v.end_scope();
        }
        v.end_scope();
    }
    if (groups_ & kTcdm) {
        v.begin_scope("tcdm");
        conflicts_id_ = v.add_wire("conflicts", 32);
        v.end_scope();
    }
    if (groups_ & kBarriers) {
        v.begin_scope("event_unit");
        barriers_id_ = v.add_wire("barriers", 32);
        v.end_scope();
    }
    v.end_scope(); // cluster
    if (groups_ & kMarkers) {
        v.begin_scope("markers");
        gpio_id_ = v.add_wire("gpio", 32);
        layer_id_ = v.add_wire("layer", 16);
        frame_id_ = v.add_wire("frame", 16);
        v.end_scope();
    }
    if (groups_ & kPower) {
        v.begin_scope("power");
        fc_power_id_ = v.add_real("fc_soc_mW");
        cl_power_id_ = v.add_real("cluster_mW");
        v.end_scope();
    }
    v.end_scope(); // gap8
    v.end_definitions();
}

void Timeline::declare_tracks() {
    for (uint32_t c = 0; c < dma_.size(); ++c)
        dma_[c].tid =
            json_->add_track(c == Mchan::kFcChannel ? std::string("dma fc") : fmt::format("dma ch{}", c));
    l3_tid_ = json_->add_track("l3 (uDMA HyperBus)");
    layers_tid_ = json_->add_track("layers");
    frames_tid_ = json_->add_track("frames");
}

std::vector<InsnTracer*> Timeline::tracers() {
    std::vector<InsnTracer*> v;
    for (auto& c : cores_)
        v.push_back(cores_traced_ ? c.get() : nullptr);
    return v;
}

void Timeline::attach() {
    Cluster& cl = soc_.cluster();
    const ClockDomain& cl_domain = cl.domain();
    if (json_ || (vcd_ && (groups_ & kDma)))
        cl.dma().set_transfer_observer([this](bool end, uint32_t ch, uint64_t cycle, uint32_t bytes,
                                              bool to_l1) { on_dma(end, ch, cycle, bytes, to_l1); });
    if (vcd_ && (groups_ & kBarriers))
        cl.event_unit().set_barrier_observer([this, &cl_domain](uint32_t, uint64_t cycle) {
            vcd_->change(cl_domain.time_of_cycle(cycle), barriers_id_, ++barriers_);
        });
    if (json_) {
        const ClockDomain& fc_domain = soc_.fc_domain();
        soc_.udma().set_transfer_observer(
            [this, &fc_domain](uint64_t start, uint64_t end, uint32_t bytes, bool rx) {
                json_->span(l3_tid_, rx ? "L3 read" : "L3 write", "l3", fc_domain.time_of_cycle(start),
                            fc_domain.time_of_cycle(end), fmt::format("{{\"bytes\":{}}}", bytes));
            });
    }
    if (json_ || (vcd_ && (groups_ & kMarkers)))
        soc_.gpio().add_observer([this](const Gpio::Change& c) { on_gpio(c.time_ps, c.padout); });
    soc_.scheduler().add_hook(*this);
}

void Timeline::on_dma(bool end, uint32_t ch, uint64_t cycle, uint32_t bytes, bool to_l1) {
    if (ch >= dma_.size()) return;
    DmaChannel& d = dma_[ch];
    const TimePs t = soc_.cluster().domain().time_of_cycle(cycle);
    if (!end) {
        d.starts.push_back(t);
        if (d.active++ == 0 && vcd_ && (groups_ & kDma)) vcd_->change(t, d.busy_id, 1);
        return;
    }
    const TimePs start = d.starts.empty() ? t : d.starts.front();
    if (!d.starts.empty()) d.starts.erase(d.starts.begin());
    d.bytes += bytes;
    if (vcd_ && (groups_ & kDma)) {
        vcd_->change(t, d.bytes_id, d.bytes);
        if (d.active > 0 && --d.active == 0) vcd_->change(t, d.busy_id, 0);
    }
    if (json_) {
        // Transfers of one channel that overlap are shown one after the other (a track's spans must nest).
        const TimePs from = std::max(start, d.last_span_end);
        json_->span(d.tid, to_l1 ? "L2 -> L1" : "L1 -> L2", "dma", from, std::max(t, from),
                    fmt::format("{{\"bytes\":{},\"accepted_us\":{}}}", bytes, trace_event_us(start)));
        d.last_span_end = std::max(t, from);
    }
}

void Timeline::on_gpio(TimePs t, uint32_t padout) {
    const uint32_t flipped = padout ^ padout_;
    padout_ = padout;
    if (vcd_ && (groups_ & kMarkers)) vcd_->change(t, gpio_id_, padout);
    if (flipped & (1u << kFramePad)) {
        if (padout & (1u << kFramePad)) {
            frame_start_ = t;
            if (vcd_ && (groups_ & kMarkers)) vcd_->change(t, frame_id_, uint64_t(frame_ + 1));
        } else {
            if (json_) json_->span(frames_tid_, fmt::format("frame {}", frame_), "frame", frame_start_, t);
            if (vcd_ && (groups_ & kMarkers)) vcd_->change(t, frame_id_, 0);
            ++frame_;
        }
    }
    if (flipped & (1u << kLayerPad)) {
        // With the layers' names (run), the edges of one inference are layers + 1: edge k ends layer k - 1
        // and starts layer k. Without (exec), every interval between two edges is one span.
        const uint64_t per_frame = layer_names_.empty() ? 0 : layer_names_.size() + 1;
        const uint64_t k = per_frame ? layer_edges_ % per_frame : layer_edges_;
        if (layer_edges_ > 0 && (per_frame == 0 || k > 0) && json_) {
            const std::string name = per_frame ? fmt::format("L{} {}", k - 1, layer_names_[k - 1])
                                               : fmt::format("interval {}", k - 1);
            json_->span(layers_tid_, name, "layer", layer_start_, t);
        }
        if (vcd_ && (groups_ & kMarkers))
            vcd_->change(t, layer_id_, per_frame ? (k + 1 < per_frame ? k + 1 : 0) : k + 1);
        layer_start_ = t;
        ++layer_edges_;
    }
}

void Timeline::sample(TimePs now) {
    for (auto& c : cores_)
        c->sample(now);
    if (vcd_ && (groups_ & kTcdm)) {
        uint64_t conflicts = 0;
        for (const CounterRef& r : bank_conflicts_)
            conflicts += r.read(now);
        vcd_->change(now, conflicts_id_, conflicts);
    }
    if (power_) {
        power::PowerSnapshot s = power_->snapshot(now);
        if (last_power_ && now > last_sample_) {
            const power::DomainEnergy e = power_->energy(*last_power_, s);
            const double seconds = double(now - last_sample_) * 1e-12;
            const double fc_mW = e.fc_J / seconds * 1e3, cl_mW = e.cl_J / seconds * 1e3;
            // The average over the period, from its start.
            if (vcd_ && (groups_ & kPower)) {
                vcd_->change_real(last_sample_, fc_power_id_, fc_mW);
                vcd_->change_real(last_sample_, cl_power_id_, cl_mW);
            }
            if (json_) json_->counter("power (mW)", last_sample_, {{"fc_soc", fc_mW}, {"cluster", cl_mW}});
        }
        last_power_ = std::move(s);
    }
    last_sample_ = now;
}

void Timeline::fire(TimePs now) {
    sample(now);
    // Every source has reached `now`: nothing before it can change any more.
    if (vcd_) vcd_->flush(now);
    next_sample_ = now + period_ps_;
}

void Timeline::finish(TimePs end) {
    if (end > last_sample_) sample(end);
    for (auto& c : cores_)
        c->finish(end);
    if (vcd_) vcd_->finish(end);
    if (json_) json_->finish();
}

} // namespace gap8::timeline
