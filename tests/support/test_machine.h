#pragma once
// A GAP8 built from the default configuration, with helpers to place code in
// L2, set registers, run until the program's final ebreak and read the result.
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "platform/gap8/default_config.h"
#include "platform/gap8/load_params.h"
#include "platform/gap8/soc.h"

namespace gap8::test {

/// Reads the default configuration once (with optional -p overrides).
Gap8Params default_params(std::initializer_list<const char*> overrides = {});

class TestMachine {
  public:
    explicit TestMachine(const Gap8Params& params = default_params());

    static constexpr uint32_t kCodeBase = 0x1C000000; ///< programs start at the L2 base
    static constexpr uint32_t kDataBase = 0x1C010000; ///< a free L2 area for data
    static constexpr uint32_t kTcdmBase = 0x1B000000; ///< FC TCDM, no extra latency

    /// Writes 32-bit words at `addr` (default: the code base) and points the FC there.
    void load_words(std::initializer_list<uint32_t> words, uint32_t addr = kCodeBase);
    void load_words(const std::vector<uint32_t>& words, uint32_t addr = kCodeBase);
    /// Writes 16-bit halfwords (compressed code).
    void load_halves(std::initializer_list<uint16_t> halves, uint32_t addr = kCodeBase);

    uint32_t& x(unsigned i) { return soc_.fc().hart().x[i]; }
    uint64_t cycles() { return soc_.fc().hart().cycles; }
    Hart& hart() { return soc_.fc().hart(); }
    Gap8Soc& soc() { return soc_; }

    /// Runs until the core stops on an unhandled trap (tests end with ebreak) or
    /// `max_cycles` pass; returns the cycles the run took.
    uint64_t run(uint64_t max_cycles = 1'000'000);
    /// The trap that stopped the run (an ebreak at the end of a test program is the normal case).
    const std::optional<Fault>& fault() { return soc_.fc().fault(); }
    /// True if the run ended on an ebreak.
    bool ended_on_ebreak();

    uint32_t peek(uint32_t addr);
    void poke(uint32_t addr, uint32_t value);

  private:
    Gap8Soc soc_;
};

} // namespace gap8::test
