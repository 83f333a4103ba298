#pragma once
// The lowest FC clock at which the HyperRAM (L3) works: the uDMA's HyperBus clock is the SoC (FC) clock
// divided (periph.udma.hyper.bus_clock_divider), and each burst must fit its command, address and latency
// clocks and at least one data clock in tCSM (periph.hyperram.max_cs_low_ns, a time). Slower, every L3
// transfer is refused: a guest fault in the middle of a run that the configuration already decided.
#include <cstdint>
#include <string>

#include "platform/gap8/params.h"

namespace gap8 {

/// The SoC (FC) clock of `p` in Hz, rounded as the SoC builds its domain.
uint64_t fc_clock_hz(const ClockParams& clocks);
/// The lowest FC clock in MHz that carries HyperRAM data (sim/udma/hyper_timing.h: hyper_min_soc_hz).
double l3_min_fc_mhz(const PeripheralParams& periph);
/// Empty if clocks.fc_mhz carries HyperRAM data, else why not, e.g. "clocks.fc_mhz 5: the HyperRAM (L3)
/// needs an FC clock of at least 8 MHz: ..." with the facts it follows from.
std::string l3_clock_problem(const Gap8Params& p);

} // namespace gap8
