#pragma once
// How long a uDMA HyperBus transfer takes (sim/udma/udma.h has the model around it).
//
// With d = bus_clock_divider, b = bytes_per_bus_clock, O = command_address_bus_clocks +
// initial_latency_bus_clocks x (double_latency ? 2 : 1) (the bus clocks of a burst before its data),
// and f the SoC clock frequency:
//   * a burst keeps CS low at most C = floor(max_cs_low_ns x f / (d x 1e9)) bus clocks, so it carries
//     at most B = (C - O) x b bytes (C <= O: the bus is too slow for the HyperRAM, an error);
//   * N bytes go in k = ceil(N / B) bursts, each O + ceil(n_i / b) bus clocks;
//   * the transfer takes  setup_latency_cycles + d x (k x O + sum_i ceil(n_i / b))  SoC cycles.
// The HyperBus clock is the SoC clock divided, so at a lower FC clock a transfer takes longer in ns
// and its bursts are shorter (tCSM is a time). The gap between bursts (CS high, tRWR) is not counted.
#include <cstdint>

#include "sim/udma/udma_params.h"

namespace gap8 {

struct HyperTransferTiming {
    uint64_t cycles = 0;          ///< SoC cycles from the start to the end (the bytes in L2 / L3)
    uint32_t bursts = 0;          ///< chip-select periods
    uint32_t max_burst_bytes = 0; ///< B at this clock
};

/// The latency bus clocks of one burst: command/address plus the (doubled) initial latency.
uint32_t hyper_burst_overhead_bus_clocks(const UdmaHyperParams& p);
/// B at SoC frequency `soc_hz`; 0 if a burst cannot even carry its overhead in tCSM.
uint32_t hyper_max_burst_bytes(const UdmaHyperParams& p, uint64_t soc_hz);
/// The lowest SoC frequency, in Hz, at which a burst carries data: C > O, i.e.
/// floor(max_cs_low_ns x f / (d x 1e9)) >= O + 1, so f_min = ceil((O + 1) x d x 1e9 / max_cs_low_ns).
/// Below it hyper_max_burst_bytes() is 0 and every HyperBus transfer is refused (a guest fault). 0 if
/// max_cs_low_ns is 0 (no clock is fast enough).
uint64_t hyper_min_soc_hz(const UdmaHyperParams& p);
/// The timing of a transfer of `bytes` (>= 1) at SoC frequency `soc_hz`; std::invalid_argument if
/// hyper_max_burst_bytes() is 0 (the message names the clocks).
HyperTransferTiming hyper_transfer_timing(const UdmaHyperParams& p, uint64_t soc_hz, uint32_t bytes);

} // namespace gap8
