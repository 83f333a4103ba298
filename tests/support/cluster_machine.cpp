#include "tests/support/cluster_machine.h"

#include <stdexcept>

namespace gap8::test {

ClusterMachine::ClusterMachine(const Gap8Params& params) : soc_(params, nullptr) {
    soc_.cluster().set_stop_on_fault(false);
}

void ClusterMachine::poke(uint32_t addr, uint32_t value) {
    if (!soc_.fc_bus().poke(addr, 4, value)) throw std::logic_error("poke: address not in RAM");
}

uint32_t ClusterMachine::peek(uint32_t addr) {
    uint32_t v = 0;
    if (!soc_.fc_bus().peek(addr, 4, v)) throw std::logic_error("peek: address not in RAM");
    return v;
}

void ClusterMachine::load_words(const std::vector<uint32_t>& words, uint32_t addr) {
    for (size_t i = 0; i < words.size(); ++i)
        poke(addr + uint32_t(4 * i), words[i]);
}

void ClusterMachine::start(uint32_t core, uint32_t pc, uint64_t cycle) {
    soc_.cluster().start_core(core, pc, cycle);
}

bool ClusterMachine::ended_on_ebreak(uint32_t core) {
    const auto& f = soc_.cluster().core(core).fault();
    return f && f->cause == TrapCause::Breakpoint;
}

void ClusterMachine::run() { soc_.scheduler().catch_up(kTimeNever); }

} // namespace gap8::test
