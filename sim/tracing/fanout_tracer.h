#pragma once
// Several instruction tracers on one core (the instruction trace, the profile, the timeline's pc):
// the core holds one InsnTracer, this one calls each of its tracers in the order they were added.
#include <vector>

#include "sim/core/ri5cy_core.h"

namespace gap8 {

class FanoutTracer : public InsnTracer {
  public:
    /// Adds `tracer` (not owned; it must outlive this one).
    void add(InsnTracer* tracer) { tracers_.push_back(tracer); }
    bool empty() const { return tracers_.empty(); }
    /// The one tracer to install: nullptr for none, the tracer itself for one, else this fan-out.
    InsnTracer* installable() {
        if (tracers_.empty()) return nullptr;
        return tracers_.size() == 1 ? tracers_.front() : this;
    }
    void on_insn(const Hart& hart, uint64_t start_cycle, uint32_t pc, const Decoded& insn) override {
        for (InsnTracer* t : tracers_)
            t->on_insn(hart, start_cycle, pc, insn);
    }

  private:
    std::vector<InsnTracer*> tracers_;
};

} // namespace gap8
