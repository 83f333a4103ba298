#include "sim/profile/core_profile.h"

namespace gap8::profile {

namespace {

constexpr std::size_t kRunning = static_cast<std::size_t>(Cause::Running);

/// The causes between two cumulative readings, with Running the rest of `cycles`.
Cost cost_between(const CauseCycles& before, const CauseCycles& after, uint64_t cycles) {
    Cost c;
    uint64_t stalls = 0;
    for (std::size_t i = 0; i < kCauses; ++i) {
        if (i == kRunning) continue;
        c.cycles[i] = after[i] - before[i];
        stalls += c.cycles[i];
    }
    c.cycles[kRunning] = cycles - stalls;
    return c;
}

bool is_call(const Decoded& d) {
    return (d.timing == TimingClass::Jal || d.timing == TimingClass::Jalr) && d.rd == 1;
}
bool is_return(const Decoded& d) { return d.timing == TimingClass::Jalr && d.rd == 0 && d.rs1 == 1; }

} // namespace

CoreProfile::CoreProfile(std::string name, const CoreProbe& probe, const FunctionTable& functions)
    : name_(std::move(name)), probe_(probe), functions_(functions), functions_cost_(functions.size()) {
    nodes_.push_back({0, FunctionTable::kUnknown, 0});
    stacks_cost_.emplace_back();
}

uint32_t CoreProfile::child(uint32_t node, uint32_t function) {
    if (nodes_[node].depth >= kMaxDepth) return node;
    const uint64_t key = uint64_t(node) << 32 | function;
    auto [it, added] = children_.try_emplace(key, uint32_t(nodes_.size()));
    if (added) {
        nodes_.push_back({node, function, nodes_[node].depth + 1});
        stacks_cost_.emplace_back();
    }
    return it->second;
}

void CoreProfile::on_insn(const Hart& h, uint64_t /*start_cycle*/, uint32_t pc, const Decoded& d) {
    const CauseCycles now = cumulative_causes(*probe_.core, h.stats.sleep_cycles);
    const uint32_t f = functions_.index_of(pc);
    if (!started_) {
        started_ = true;
        last_end_ = probe_.life->start_cycle;
        last_function_ = f;
        node_ = last_node_ = child(0, f);
    }
    // Of the cycles between the last instruction's end and this one's, the sleep (on the event unit, after
    // p.elw) and a trap's entry are the previous instruction's function's; the rest (this instruction's
    // fetch: an icache miss) is this instruction's.
    Cost gap;
    const auto sleep = static_cast<std::size_t>(Cause::Sleep),
               trap = static_cast<std::size_t>(Cause::TrapEntry);
    gap.cycles[sleep] = now[sleep] - last_causes_[sleep];
    gap.cycles[trap] = now[trap] - last_causes_[trap];
    functions_cost_[last_function_].add(gap);
    stacks_cost_[last_node_].add(gap);
    CauseCycles before = last_causes_;
    before[sleep] = now[sleep];
    before[trap] = now[trap];
    // This instruction, in the stack it runs in: a function other than the stack's top replaces it (a
    // tail call, a jump, falling through into the next function).
    if (nodes_[node_].function != f) node_ = child(nodes_[node_].parent, f);
    Cost own = cost_between(before, now, h.cycles - last_end_ - gap.cycles[sleep] - gap.cycles[trap]);
    own.instructions = 1;
    functions_cost_[f].add(own);
    stacks_cost_[node_].add(own);
    const uint32_t own_node = node_;
    ++instructions_;
    if (is_call(d))
        node_ = child(node_, functions_.index_of(h.pc));
    else if (is_return(d) && nodes_[node_].depth > 1)
        node_ = nodes_[node_].parent;
    last_end_ = h.cycles;
    last_causes_ = now;
    last_function_ = f;
    last_node_ = own_node;
}

Cost CoreProfile::pending(TimePs at) const {
    if (!started_) return {};
    CauseCycles now = cumulative_causes(*probe_.core, probe_.asleep_cycles(at));
    return cost_between(last_causes_, now, probe_.cycle_count(at) - last_end_);
}

std::vector<Cost> CoreProfile::by_function(TimePs at) const {
    std::vector<Cost> v = functions_cost_;
    if (started_) v[last_function_].add(pending(at));
    return v;
}

std::vector<Cost> CoreProfile::by_stack(TimePs at) const {
    std::vector<Cost> v = stacks_cost_;
    if (started_) v[last_node_].add(pending(at));
    return v;
}

} // namespace gap8::profile
