# cmake/LayerCycles.cmake on small graphs: layers pass, a cycle is found.
cmake_minimum_required(VERSION 3.25)
include(${ROOT}/cmake/LayerCycles.cmake)

set(GAP8_USES_sim/engine "")
set(GAP8_USES_sim/mem sim/engine)
set(GAP8_USES_sim/isa sim/mem)
set(GAP8_USES_sim/core sim/isa sim/mem)
gap8_find_layer_cycle(cycle sim/core sim/isa sim/mem sim/engine)
if(cycle)
  message(FATAL_ERROR "layers taken for a cycle: ${cycle}")
endif()

# mem -> isa -> core -> mem, as before issue 9; engine is not part of it.
set(GAP8_USES_sim/mem sim/engine sim/core)
gap8_find_layer_cycle(cycle sim/core sim/isa sim/mem sim/engine)
list(SORT cycle)
if(NOT cycle STREQUAL "sim/core;sim/isa;sim/mem")
  message(FATAL_ERROR "expected the cycle sim/core, sim/isa, sim/mem; found '${cycle}'")
endif()

# A folder above the cycle (it uses it, nothing of it uses the folder) is not reported.
set(GAP8_USES_sim/cluster sim/core)
gap8_find_layer_cycle(cycle sim/cluster sim/core sim/isa sim/mem sim/engine)
list(SORT cycle)
if(NOT cycle STREQUAL "sim/core;sim/isa;sim/mem")
  message(FATAL_ERROR "expected the cycle sim/core, sim/isa, sim/mem without sim/cluster; found '${cycle}'")
endif()
