# libFuzzer targets. The host build uses g++, and libFuzzer needs clang, so each target's sources are
# compiled again by clang++ -fsanitize=fuzzer,address,undefined through a custom command
# (gap8_fuzz_target below). Each target runs in CTest for a short time on seeds of its own
# (tests/fuzz/seeds/<name>/, plus those a seed writer makes); crash inputs found earlier are regression
# tests in tests/fuzz/regressions/<name>/, replayed by the fuzz.<name>.regressions test.
find_program(GAP8SIM_FUZZ_CXX NAMES clang++-14 clang++)
set(fuzz_ok FALSE)
if(GAP8SIM_FUZZ_CXX)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
  file(WRITE ${probe} "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${GAP8SIM_FUZZ_CXX} -fsanitize=fuzzer,address,undefined ${probe} -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                  RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(probe_rc EQUAL 0)
    set(fuzz_ok TRUE)
  endif()
endif()
if(NOT fuzz_ok)
  message(STATUS "fuzz targets: clang++ with libFuzzer not found (install clang and libclang-rt-14-dev); tests skipped")
endif()

# Seconds each fuzz test runs in CTest (-DGAP8SIM_FUZZ_SECONDS=300 for a longer local campaign).
set(GAP8SIM_FUZZ_SECONDS 10 CACHE STRING "seconds each libFuzzer target runs in CTest")

# gap8_fuzz_target(NAME SOURCES src... [LIBS -lfoo...] [SEED_WRITER target] [SEED_DIRS dir...])
# Builds <NAME>_fuzzer from SOURCES (the fuzz entry point first) and adds the CTest tests fuzz.<NAME> (a
# short run from the seeds) and fuzz.<NAME>.regressions (every file of regressions/<NAME>/ once).
function(gap8_fuzz_target name)
  cmake_parse_arguments(F "" "SEED_WRITER" "SOURCES;LIBS;SEED_DIRS" ${ARGN})
  if(NOT fuzz_ok)
    foreach(t fuzz.${name} fuzz.${name}.regressions)
      add_test(NAME ${t}
               COMMAND sh -c "echo 'SKIPPED: clang++ with -fsanitize=fuzzer (libclang-rt-14-dev) is not installed'; exit 77")
      set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77)
    endforeach()
    return()
  endif()
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/*.h ${CMAKE_SOURCE_DIR}/kernels/*.h
       ${CMAKE_SOURCE_DIR}/platform/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.h
       ${CMAKE_SOURCE_DIR}/tests/support/*.h)
  set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/${name}_fuzzer)
  add_custom_command(OUTPUT ${fuzzer}
    COMMAND ${GAP8SIM_FUZZ_CXX} -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -DFMT_SHARED -I${CMAKE_SOURCE_DIR} -I${CMAKE_BINARY_DIR}/generated
            ${F_SOURCES} ${F_LIBS} -lfmt -o ${fuzzer}
    DEPENDS ${F_SOURCES} ${headers}
    COMMENT "Building the ${name} fuzz target with clang++ (libFuzzer, ASan, UBSan)")
  add_custom_target(${name}_fuzz ALL DEPENDS ${fuzzer})
  set(writer "-")
  if(F_SEED_WRITER)
    set(writer $<TARGET_FILE:${F_SEED_WRITER}>)
  endif()
  set(seed_dirs ${F_SEED_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
    list(PREPEND seed_dirs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  endif()
  add_test(NAME fuzz.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${fuzzer} ${writer} ${CMAKE_CURRENT_BINARY_DIR}/work/${name}
                   ${GAP8SIM_FUZZ_SECONDS} ${seed_dirs})
  math(EXPR timeout "${GAP8SIM_FUZZ_SECONDS} + 110")
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT ${timeout} LABELS fuzz)
  add_test(NAME fuzz.${name}.regressions
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/replay_regressions.sh ${fuzzer} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz.${name}.regressions PROPERTIES TIMEOUT 120 LABELS fuzz)
endfunction()

# The seed writers are host programs (g++) that write small valid files with the project's own writers.
add_executable(rld_fuzz_seeds write_seeds.cpp)
target_link_libraries(rld_fuzz_seeds PRIVATE gap8sim_lib)

gap8_fuzz_target(rld_reader
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rld_reader_fuzz.cpp ${CMAKE_SOURCE_DIR}/sim/trace/rld_reader.cpp
          ${CMAKE_SOURCE_DIR}/sim/trace/rld_format.cpp ${CMAKE_SOURCE_DIR}/sim/trace/trace_stats.cpp
          ${CMAKE_SOURCE_DIR}/sim/trace/power_channels.cpp
  SEED_WRITER rld_fuzz_seeds
  SEED_DIRS ${CMAKE_SOURCE_DIR}/data/rocketlogger-samples)

# The PGM reader of `gap8sim infer --input` (kernels/ref/pgm.cpp); seeds: tests/fuzz/seeds/pgm_reader/.
gap8_fuzz_target(pgm_reader
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pgm_reader_fuzz.cpp ${CMAKE_SOURCE_DIR}/kernels/ref/pgm.cpp
          ${CMAKE_SOURCE_DIR}/kernels/ref/input_file.cpp ${CMAKE_SOURCE_DIR}/kernels/ref/image.cpp)

# The .npy reader of network files (kernels/netfile/npy.cpp); seeds: tests/fuzz/seeds/npy_reader/.
gap8_fuzz_target(npy_reader
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/npy_reader_fuzz.cpp ${CMAKE_SOURCE_DIR}/kernels/netfile/npy.cpp
          ${CMAKE_SOURCE_DIR}/kernels/ref/input_file.cpp)

# The tidy-CSV reader (the logger's CSV is written only: there is no reader of it to fuzz). Seeds: the
# small CSVs in seeds/tidy_csv/ (written by `gap8sim trace synth/convert` and by hand).
gap8_fuzz_target(tidy_csv
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tidy_csv_fuzz.cpp ${CMAKE_SOURCE_DIR}/sim/trace/tidy_csv_reader.cpp
          ${CMAKE_SOURCE_DIR}/sim/trace/tidy_csv.cpp ${CMAKE_SOURCE_DIR}/sim/trace/decimal.cpp
          ${CMAKE_SOURCE_DIR}/sim/trace/rld_format.cpp ${CMAKE_SOURCE_DIR}/sim/trace/power_channels.cpp
          ${CMAKE_SOURCE_DIR}/sim/trace/atomic_file.cpp ${CMAKE_SOURCE_DIR}/sim/trace/cleanup_registry.cpp)

# The configuration: a YAML overlay over the built-in GAP8 configuration, and one -p assignment. The
# built-in text is the one cmake/EmbedFile.cmake generates for the simulator.
set(config_sources
    ${CMAKE_SOURCE_DIR}/sim/config/config.cpp ${CMAKE_SOURCE_DIR}/sim/config/dump_yaml.cpp
    ${CMAKE_SOURCE_DIR}/sim/config/located_error.cpp ${CMAKE_SOURCE_DIR}/sim/config/scalar.cpp
    ${CMAKE_SOURCE_DIR}/sim/config/schema_lookup.cpp ${CMAKE_SOURCE_DIR}/sim/config/closest_name.cpp
    ${CMAKE_SOURCE_DIR}/sim/config/yaml_reader.cpp
    ${CMAKE_SOURCE_DIR}/platform/gap8/param_decls.cpp ${CMAKE_SOURCE_DIR}/platform/gap8/schema.cpp
    ${CMAKE_SOURCE_DIR}/platform/gap8/default_config.cpp ${CMAKE_SOURCE_DIR}/platform/gap8/load_params.cpp
    ${CMAKE_BINARY_DIR}/generated/embedded/gap8_default_yaml.cpp)
gap8_fuzz_target(config_overlay
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/config_overlay_fuzz.cpp ${config_sources}
  LIBS -lyaml-cpp)
gap8_fuzz_target(config_override
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/config_override_fuzz.cpp ${config_sources}
  LIBS -lyaml-cpp)

# The ELF loader (sim/loader) on any bytes, and loading what it accepts into the default GAP8 memories
# (platform/gap8/load_image.cpp, the code Gap8Soc::load uses, on a bus of RAMs: sim/mem).
add_executable(elf_fuzz_seeds write_elf_seeds.cpp)
target_include_directories(elf_fuzz_seeds PRIVATE ${CMAKE_SOURCE_DIR})
file(GLOB elf_loader_srcs ${CMAKE_SOURCE_DIR}/sim/loader/*.cpp)
gap8_fuzz_target(elf_loader
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/elf_loader_fuzz.cpp ${elf_loader_srcs}
          ${CMAKE_SOURCE_DIR}/platform/gap8/load_image.cpp ${CMAKE_SOURCE_DIR}/sim/mem/bus.cpp
          ${CMAKE_SOURCE_DIR}/sim/mem/ram.cpp ${CMAKE_SOURCE_DIR}/sim/mem/tcdm.cpp
          ${CMAKE_SOURCE_DIR}/sim/mem/soc_bridge.cpp ${CMAKE_SOURCE_DIR}/sim/engine/clock_domain.cpp
  SEED_WRITER elf_fuzz_seeds)

# The ONNX importer (kernels/onnx) on any bytes, and ref::infer on what it accepts. Seeds: the small graph
# of onnx_seed_model.h (every pattern, under 4 KiB: runs use -max_len=4096) and DORY's three example
# models (the writer copies them from data/dory-examples; a run reads their first 4 KiB).
add_executable(onnx_fuzz_seeds write_onnx_seeds.cpp)
target_include_directories(onnx_fuzz_seeds PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(onnx_fuzz_seeds PRIVATE GAP8SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(onnx_fuzz_seeds PRIVATE kernels_onnx) # brings onnx_proto with its ONNX_ML definition
gap8_fuzz_target(onnx_import
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/onnx_import_fuzz.cpp ${CMAKE_SOURCE_DIR}/kernels/onnx/onnx_import.cpp
          ${CMAKE_SOURCE_DIR}/kernels/onnx/graph.cpp ${CMAKE_SOURCE_DIR}/kernels/onnx/layers.cpp
          ${CMAKE_SOURCE_DIR}/kernels/ref/infer.cpp ${CMAKE_SOURCE_DIR}/kernels/ref/ops.cpp
          ${CMAKE_SOURCE_DIR}/kernels/ref/requant_range.cpp
          ${CMAKE_SOURCE_DIR}/kernels/ref/input_file.cpp ${CMAKE_SOURCE_DIR}/kernels/net/layer.cpp
  LIBS -DONNX_ML=1 -DONNX_NAMESPACE=onnx -lonnx_proto -lprotobuf
  SEED_WRITER onnx_fuzz_seeds)

# The GDB server's packet parser and the protocol's commands (sim/debug/rsp_framing.cpp, gdb_protocol.cpp) over
# a fake target (tests/support/fake_debug_target.h). Seeds: tests/fuzz/seeds/gdb_packet/ (a gdb-multiarch
# session's packets, memory writes, malformed packets).
gap8_fuzz_target(gdb_packet
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gdb_packet_fuzz.cpp ${CMAKE_SOURCE_DIR}/sim/debug/rsp_framing.cpp
          ${CMAKE_SOURCE_DIR}/sim/debug/rsp_hex.cpp ${CMAKE_SOURCE_DIR}/sim/debug/gdb_protocol.cpp
          ${CMAKE_SOURCE_DIR}/sim/debug/registers.cpp)
