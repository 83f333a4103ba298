# The simulator's layers (sim/README.md): one static library per source folder, and the
# folders each may include declared once, where the library is.
#
#   gap8_layer(<folder> [USES <folder>...] [LIBS <target>...] [EXCLUDE <file>...])
#     builds the library <folder with '/' as '_'> (sim/mem -> sim_mem) from <folder>/*.cpp
#     (but the EXCLUDE files), links the USES folders' libraries and LIBS publicly, and checks
#     the folder's includes against USES at build time (gap8_check_layers).
#   gap8_check_layers(<target> <folder> [USES <folder>...])
#     makes <target> depend on a check (cmake/CheckLayers.cmake, run by `cmake -P`) that every
#     `#include "top/folder/file.h"` in <folder>/*.h and *.cpp names <folder> itself or one of
#     USES; any other fails the build. The check re-runs whenever one of those files changes.
#   gap8_check_layer_cycles()
#     after every gap8_layer: fails the configure if the declared USES form a cycle (a check
#     of includes against USES alone would let two folders declare each other).
# Every gap8_layer library is also recorded in the global property GAP8_LAYER_LIBRARIES.

set(GAP8_CHECK_LAYERS_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/CheckLayers.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/LayerCycles.cmake)

function(gap8_layer_target out folder)
  string(REPLACE "/" "_" name ${folder})
  set(${out} ${name} PARENT_SCOPE)
endfunction()

function(gap8_check_layers target folder)
  cmake_parse_arguments(ARG "" "" "USES" ${ARGN})
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${folder}/*.h ${CMAKE_SOURCE_DIR}/${folder}/*.cpp)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/layers/${target}.stamp)
  # Lists travel as comma-separated strings: a ';' would split the command's arguments.
  string(REPLACE ";" "," uses "${ARG_USES}")
  string(REPLACE ";" "," file_list "${files}")
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DFOLDER=${folder} -DUSES=${uses} -DFILES=${file_list}
            -DSTAMP=${stamp} -P ${GAP8_CHECK_LAYERS_SCRIPT}
    DEPENDS ${files} ${GAP8_CHECK_LAYERS_SCRIPT}
    COMMENT "Checking that ${folder} includes only the layers it declares"
    VERBATIM)
  add_custom_target(${target}_layers DEPENDS ${stamp})
  add_dependencies(${target} ${target}_layers)
endfunction()

function(gap8_layer folder)
  cmake_parse_arguments(ARG "" "" "USES;LIBS;EXCLUDE" ${ARGN})
  gap8_layer_target(target ${folder})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${folder}/*.cpp)
  foreach(file IN LISTS ARG_EXCLUDE)
    list(REMOVE_ITEM srcs ${CMAKE_SOURCE_DIR}/${folder}/${file})
  endforeach()
  add_library(${target} STATIC ${srcs})
  # Every include names its folder from the source root: "sim/mem/bus.h".
  target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR})
  set(deps)
  foreach(use IN LISTS ARG_USES)
    gap8_layer_target(dep ${use})
    list(APPEND deps ${dep})
  endforeach()
  target_link_libraries(${target} PUBLIC ${deps} ${ARG_LIBS})
  set_property(GLOBAL APPEND PROPERTY GAP8_LAYER_LIBRARIES ${target})
  set_property(GLOBAL APPEND PROPERTY GAP8_LAYER_FOLDERS ${folder})
  set_property(GLOBAL PROPERTY GAP8_USES_${folder} ${ARG_USES})
  gap8_check_layers(${target} ${folder} USES ${ARG_USES})
endfunction()

function(gap8_check_layer_cycles)
  get_property(folders GLOBAL PROPERTY GAP8_LAYER_FOLDERS)
  foreach(folder IN LISTS folders)
    get_property(GAP8_USES_${folder} GLOBAL PROPERTY GAP8_USES_${folder})
  endforeach()
  gap8_find_layer_cycle(cycle ${folders})
  if(cycle)
    string(REPLACE ";" ", " cycle "${cycle}")
    message(FATAL_ERROR "The layers' USES form a cycle through: ${cycle} (sim/README.md: each folder may use "
                        "only folders below it)")
  endif()
endfunction()
