#pragma once
// Runs a short program (one instruction under test, then ebreak) on the FC from TCDM, over and
// over with different register values: for the per-instruction tests against host references.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/encode.h"
#include "tests/support/test_machine.h"

namespace gap8::test {

class InsnRunner {
  public:
    static constexpr uint32_t kCode = TestMachine::kTcdmBase;

    /// `words` is followed by an ebreak.
    void load(std::vector<uint32_t> words) {
        words.push_back(kEbreak);
        m_.load_words(words, kCode);
    }
    void load(uint32_t word) { load(std::vector<uint32_t>{word}); }

    /// Clears the registers, sets `regs`, runs to the ebreak; false if it stopped on anything else.
    bool run(std::initializer_list<std::pair<unsigned, uint32_t>> regs, uint64_t max_cycles = 10'000) {
        m_.soc().fc().reset(kCode);
        for (auto [r, v] : regs)
            m_.x(r) = v;
        m_.run(max_cycles);
        return m_.ended_on_ebreak();
    }
    uint32_t x(unsigned r) { return m_.x(r); }
    TestMachine& machine() { return m_; }

  private:
    TestMachine m_;
};

} // namespace gap8::test
