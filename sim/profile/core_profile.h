#pragma once
// One core's profile: its cycles, instructions and stall cycles by cause, per function (from the ELF's
// symbols) and per call stack. An InsnTracer (the tracing loop): each instruction's cycles, from the end of
// the one before (its fetch's icache stall included) to its own end, go to the function it is in, except a
// sleep on the event unit and a trap's entry between them, which go to the function of the instruction
// before them: as the code regions count them (sim/core/region_clock.h). The causes are differences of the
// core's own counters (stall_causes.h), so every column adds up, over the functions, to the core's registry
// counter.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/core/core_activity.h"
#include "sim/core/ri5cy_core.h"
#include "sim/profile/function_table.h"
#include "sim/profile/stall_causes.h"

namespace gap8::profile {

/// What one function (or one call stack) cost.
struct Cost {
    uint64_t instructions = 0;
    CauseCycles cycles{}; ///< by Cause; Running is what the other causes leave of the cycles

    uint64_t total_cycles() const {
        uint64_t n = 0;
        for (uint64_t c : cycles)
            n += c;
        return n;
    }
    void add(const Cost& o) {
        instructions += o.instructions;
        for (std::size_t i = 0; i < kCauses; ++i)
            cycles[i] += o.cycles[i];
    }
    void subtract(const Cost& o) {
        instructions -= o.instructions;
        for (std::size_t i = 0; i < kCauses; ++i)
            cycles[i] -= o.cycles[i];
    }
};

/// A call stack: functions from the outermost, as FunctionTable indices.
struct StackNode {
    uint32_t parent = 0;   ///< the caller's node (the root is its own parent)
    uint32_t function = 0; ///< FunctionTable index (the root's is kUnknown)
    uint32_t depth = 0;
};

class CoreProfile : public InsnTracer {
  public:
    /// Calls deeper than this are folded into their caller's stack (a runaway recursion stays bounded).
    static constexpr uint32_t kMaxDepth = 64;

    /// `probe` gives the core, its state and its first start; `functions` must outlive the profile.
    CoreProfile(std::string name, const CoreProbe& probe, const FunctionTable& functions);

    void on_insn(const Hart& hart, uint64_t start_cycle, uint32_t pc, const Decoded& insn) override;

    const std::string& name() const { return name_; }
    /// Per function (FunctionTable index) as of `at`: what is settled, plus the cycles since the last
    /// instruction (a sleeping core asleep up to `at`, as the registry counts it) in the current function.
    std::vector<Cost> by_function(TimePs at) const;
    /// The same per call stack node (stacks()).
    std::vector<Cost> by_stack(TimePs at) const;
    const std::vector<StackNode>& stacks() const { return nodes_; }
    /// Instructions traced.
    uint64_t instructions() const { return instructions_; }

  private:
    /// Cycles and causes since the last instruction's end, up to `at`.
    Cost pending(TimePs at) const;
    uint32_t child(uint32_t node, uint32_t function);

    std::string name_;
    const CoreProbe& probe_;
    const FunctionTable& functions_;
    bool started_ = false;
    uint64_t last_end_ = 0;      ///< the cycle count after the last instruction
    CauseCycles last_causes_{};  ///< the cumulative causes then
    uint32_t last_function_ = 0; ///< the function of the last instruction
    uint32_t node_ = 0;          ///< the stack the next instruction runs in
    uint32_t last_node_ = 0;     ///< the stack of the last instruction
    uint64_t instructions_ = 0;
    std::vector<Cost> functions_cost_, stacks_cost_;
    std::vector<StackNode> nodes_;
    std::unordered_map<uint64_t, uint32_t> children_; ///< (parent << 32 | function) -> node
};

} // namespace gap8::profile
