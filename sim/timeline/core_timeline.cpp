#include "sim/timeline/core_timeline.h"

namespace gap8::timeline {

namespace {

using profile::Cause;

constexpr std::size_t idx(Cause c) { return static_cast<std::size_t>(c); }

bool is_call(const Decoded& d) {
    return (d.timing == TimingClass::Jal || d.timing == TimingClass::Jalr) && d.rd == 1;
}
bool is_return(const Decoded& d) { return d.timing == TimingClass::Jalr && d.rd == 0 && d.rs1 == 1; }

} // namespace

CoreTimeline::CoreTimeline(const CoreProbe& probe, const profile::FunctionTable& functions, VcdSignals vcd,
                           Track track)
    : probe_(probe), functions_(functions), vcd_(vcd), track_(track) {}

void CoreTimeline::set_state(TimePs t, CoreState s, Cause cause) {
    state_ = s;
    if (!vcd_.vcd || !vcd_.state) return;
    vcd_.vcd->change(t, vcd_.state_id, uint64_t(s));
    vcd_.vcd->change(t, vcd_.stall_id, s == CoreState::Stalled ? uint64_t(cause) : 0);
}

void CoreTimeline::on_insn(const Hart& h, uint64_t start, uint32_t pc, const Decoded& d) {
    const profile::CauseCycles now = profile::cumulative_causes(*probe_.core, h.stats.sleep_cycles);
    if (!started_) {
        started_ = true;
        last_end_ = probe_.life->start_cycle;
        if (track_.writer) calls_.push_back({functions_.index_of(pc), time_of(start)});
    }
    // Between the last instruction's end and this one's start: a sleep, a trap's entry, this one's fetch.
    uint64_t t = last_end_;
    if (const uint64_t slept = now[idx(Cause::Sleep)] - last_causes_[idx(Cause::Sleep)]; slept > 0) {
        if (state_ != CoreState::Sleeping) set_state(time_of(t), CoreState::Sleeping);
        t += slept;
    }
    if (const uint64_t trap = now[idx(Cause::TrapEntry)] - last_causes_[idx(Cause::TrapEntry)]; trap > 0) {
        set_state(time_of(t), CoreState::Stalled, Cause::TrapEntry);
        t += trap;
    }
    if (vcd_.vcd && vcd_.pc) vcd_.vcd->change(time_of(std::min(t, start)), vcd_.pc_id, pc);
    if (start > t) set_state(time_of(t), CoreState::Stalled, Cause::IcacheMiss);
    // This instruction's stalls (sleep and a trap's entry are the gap's, before it).
    uint64_t stalls = 0, worst_cycles = 0;
    std::size_t worst = idx(Cause::Running); // the cause of most of them
    for (std::size_t i = 0; i < profile::kCauses; ++i) {
        if (i == idx(Cause::Running) || i == idx(Cause::Sleep) || i == idx(Cause::TrapEntry) ||
            i == idx(Cause::IcacheMiss))
            continue;
        const uint64_t c = now[i] - last_causes_[i];
        stalls += c;
        if (c > worst_cycles) worst = i, worst_cycles = c;
    }
    const uint64_t cycles = h.cycles - start;
    const TimePs t0 = time_of(start);
    set_state(t0, CoreState::Running);
    if (stalls > 0)
        set_state(time_of(start + (cycles > stalls ? cycles - stalls : 0)), CoreState::Stalled, Cause(worst));
    if (track_.writer) {
        if (is_call(d)) {
            calls_.push_back({functions_.index_of(h.pc), time_of(h.cycles)});
        } else if (is_return(d) && calls_.size() > 1) {
            const Call c = calls_.back();
            calls_.pop_back();
            const TimePs end = time_of(h.cycles);
            if (end - c.start >= track_.min_span_ps)
                track_.writer->span(track_.tid, functions_.name(c.function), "call", c.start, end);
        }
    }
    last_end_ = h.cycles;
    last_causes_ = now;
}

void CoreTimeline::sample(TimePs now) {
    if (started_ && probe_.life->state == CoreLife::State::Sleeping && state_ != CoreState::Sleeping) {
        const TimePs t = time_of(probe_.core->awake_cycles());
        if (t < now) set_state(t, CoreState::Sleeping);
    }
}

void CoreTimeline::finish(TimePs end) {
    while (track_.writer && !calls_.empty()) {
        const Call c = calls_.back();
        calls_.pop_back();
        if (end - c.start >= track_.min_span_ps || calls_.empty())
            track_.writer->span(track_.tid, functions_.name(c.function), "call", c.start,
                                std::max(end, c.start));
    }
}

} // namespace gap8::timeline
