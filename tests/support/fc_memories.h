#pragma once
// The FC's RAMs of the default memory map (configs/gap8.yaml) on a bus of their own: what a loader test
// or the ELF fuzz target loads a program into without building a whole SoC. Header-only, so that the
// fuzz target (compiled apart by clang++) can use it.
#include "sim/engine/run_control.h"
#include "sim/mem/bus.h"
#include "sim/mem/ram.h"

namespace gap8::test {

struct FcMemories {
    RunControl run;
    Ram rom{"rom", 0x2000}, fc_tcdm{"fc_tcdm", 0x4000}, l2{"l2", 0x80000};
    Bus bus{BusClient{}, run};

    /// `with_tcdm_alias`: also map the FC TCDM at 0 (its alias), as the SoC does.
    explicit FcMemories(bool with_tcdm_alias) {
        rom.set_read_only();
        bus.add({.name = "fc_tcdm", .base = 0x1B000000, .size = 0x4000, .ram = &fc_tcdm});
        bus.add({.name = "l2", .base = 0x1C000000, .size = 0x80000, .ram = &l2});
        bus.add({.name = "rom", .base = 0x1A000000, .size = 0x2000, .ram = &rom});
        if (with_tcdm_alias) bus.add({.name = "fc_tcdm_alias", .base = 0x0, .size = 0x4000, .ram = &fc_tcdm});
    }
};

} // namespace gap8::test
