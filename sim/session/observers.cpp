#include "sim/session/observers.h"

#include <fmt/format.h>

namespace gap8::session {

RunObservers::RunObservers(ObserverRequest request) : request_(std::move(request)) {
    if (!request_.profile.empty()) {
        profile_file_.emplace(request_.profile);
        folded_file_.emplace(request_.profile + ".folded");
    }
    if (!request_.vcd.empty()) vcd_file_.emplace(request_.vcd);
    if (!request_.timeline.empty()) json_file_.emplace(request_.timeline);
}

void RunObservers::attach(Gap8Soc& soc, const loader::ElfImage& image, const power::PowerModel* power,
                          const std::vector<InsnTracer*>& insn_traces) {
    const std::size_t cores = 1 + soc.cluster().cores();
    for (std::size_t i = 0; i < cores; ++i)
        fanouts_.push_back(std::make_unique<FanoutTracer>());
    for (std::size_t i = 0; i < insn_traces.size() && i < cores; ++i)
        if (insn_traces[i]) fanouts_[i]->add(insn_traces[i]);
    if (profile_file_) {
        profile_ = std::make_unique<profile::Profile>(soc, image);
        for (std::size_t i = 0; i < cores; ++i)
            fanouts_[i]->add(profile_->cores()[i].get());
    }
    if (vcd_file_ || json_file_) {
        timeline::TimelineOptions o;
        o.vcd = vcd_file_ ? vcd_file_->get() : nullptr;
        o.vcd_groups = request_.vcd_groups;
        o.json = json_file_ ? json_file_->get() : nullptr;
        o.version = request_.version;
        timeline_ = std::make_unique<timeline::Timeline>(soc, image, power, o);
        const std::vector<InsnTracer*> t = timeline_->tracers();
        for (std::size_t i = 0; i < cores; ++i)
            if (t[i]) fanouts_[i]->add(t[i]);
        timeline_->attach();
    }
    soc.fc().set_tracer(fanouts_[0]->installable());
    for (uint32_t i = 0; i < soc.cluster().cores(); ++i)
        soc.cluster().core(i).set_tracer(fanouts_[i + 1]->installable());
    if (profile_)
        soc.gpio().add_observer([this](const Gpio::Change& c) {
            // The layer pad (pad 0, kernels/run/markers.h): a layer boundary.
            if (((c.padout ^ profile_pads_) & 1u) != 0) profile_->on_layer_edge(c.time_ps);
            profile_pads_ = c.padout;
        });
}

void RunObservers::set_layers(const std::vector<std::string>& names,
                              const std::vector<CodeRegionSpec>& regions) {
    if (profile_) profile_->set_layers(names, regions);
    if (timeline_) timeline_->set_layers(names);
}

void RunObservers::finish_noexcept(TimePs end) noexcept {
    try {
        finish(end);
    } catch (const std::exception& e) {
        error_ = fmt::format("cannot write the profile or the timelines: {}", e.what());
    }
}

void RunObservers::finish(TimePs end) {
    if (finished_) return;
    finished_ = true;
    if (timeline_) timeline_->finish(end);
    if (profile_) {
        profile::write_table(profile_file_->get(), *profile_, end);
        profile::write_folded(folded_file_->get(), *profile_, end);
    }
    for (auto* f : {&profile_file_, &folded_file_, &vcd_file_, &json_file_})
        if (*f) (*f)->commit();
}

} // namespace gap8::session
