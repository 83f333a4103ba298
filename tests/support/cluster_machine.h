#pragma once
// A GAP8 whose cluster cores run hand-assembled code directly (no FC, no runtime): load
// words into L1 or L2, start cores at chosen pcs and cycles, run until every core has
// stopped on its final ebreak (or sleeps with nothing pending), then read cycles and
// registers per core.
#include <cstdint>
#include <vector>

#include "platform/gap8/soc.h"
#include "tests/support/test_machine.h"

namespace gap8::test {

class ClusterMachine {
  public:
    explicit ClusterMachine(const Gap8Params& params = default_params());

    static constexpr uint32_t kL1Code = 0x10008000; ///< code in L1: no icache, no bank booking on fetch
    static constexpr uint32_t kL2Code = 0x1C000000; ///< code in L2: through the shared icache

    void load_words(const std::vector<uint32_t>& words, uint32_t addr);
    void poke(uint32_t addr, uint32_t value);
    uint32_t peek(uint32_t addr);

    /// Starts cluster core `core` at `pc` with registers cleared, at cluster cycle `cycle`.
    void start(uint32_t core, uint32_t pc, uint64_t cycle = 0);
    Hart& hart(uint32_t core) { return soc_.cluster().core(core).hart(); }
    uint32_t& x(uint32_t core, unsigned reg) { return hart(core).x[reg]; }
    /// The cluster cycle at which the core's last instruction (the ebreak) completed.
    uint64_t cycles(uint32_t core) { return hart(core).cycles; }
    bool ended_on_ebreak(uint32_t core);

    /// Runs until no core runs and no event is pending.
    void run();
    Gap8Soc& soc() { return soc_; }
    Cluster& cluster() { return soc_.cluster(); }

  private:
    Gap8Soc soc_;
};

} // namespace gap8::test
