#include "tests/support/test_machine.h"

#include <stdexcept>

namespace gap8::test {

Gap8Params default_params(std::initializer_list<const char*> overrides) {
    config::Config cfg = default_config();
    for (const char* o : overrides)
        cfg.apply_override(o);
    return load_params(cfg);
}

TestMachine::TestMachine(const Gap8Params& params) : soc_(params, nullptr) { soc_.fc().reset(kCodeBase); }

void TestMachine::load_words(const std::vector<uint32_t>& words, uint32_t addr) {
    for (size_t i = 0; i < words.size(); ++i)
        poke(addr + uint32_t(4 * i), words[i]);
    soc_.fc().reset(addr);
}

void TestMachine::load_words(std::initializer_list<uint32_t> words, uint32_t addr) {
    load_words(std::vector<uint32_t>(words), addr);
}

void TestMachine::load_halves(std::initializer_list<uint16_t> halves, uint32_t addr) {
    uint32_t a = addr;
    for (uint16_t h : halves) {
        if (!soc_.fc_bus().poke(a, 2, h)) throw std::logic_error("load_halves: address not in RAM");
        a += 2;
    }
    soc_.fc().reset(addr);
}

uint64_t TestMachine::run(uint64_t max_cycles) {
    uint64_t start = cycles();
    soc_.fc().run(start + max_cycles);
    return cycles() - start;
}

bool TestMachine::ended_on_ebreak() { return fault() && fault()->cause == TrapCause::Breakpoint; }

uint32_t TestMachine::peek(uint32_t addr) {
    uint32_t v = 0;
    if (!soc_.fc_bus().peek(addr, 4, v)) throw std::logic_error("peek: address not in RAM");
    return v;
}

void TestMachine::poke(uint32_t addr, uint32_t value) {
    if (!soc_.fc_bus().poke(addr, 4, value)) throw std::logic_error("poke: address not in RAM");
}

} // namespace gap8::test
