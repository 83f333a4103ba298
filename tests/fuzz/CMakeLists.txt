# libFuzzer target for the RLD reader. The host build uses g++, and libFuzzer needs clang, so the reader
# sources are compiled again by clang++ -fsanitize=fuzzer,address,undefined through a custom command.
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

set(samples_dir ${CMAKE_SOURCE_DIR}/../shared/data/rocketlogger-samples)
if(fuzz_ok)
  set(fuzz_srcs ${CMAKE_CURRENT_SOURCE_DIR}/rld_reader_fuzz.cpp ${CMAKE_SOURCE_DIR}/sim/trace/rld_reader.cpp
      ${CMAKE_SOURCE_DIR}/sim/trace/rld_format.cpp)
  file(GLOB fuzz_headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/trace/*.h)
  set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/rld_reader_fuzzer)
  add_custom_command(OUTPUT ${fuzzer}
    COMMAND ${GAP8SIM_FUZZ_CXX} -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -DFMT_SHARED -I${CMAKE_SOURCE_DIR} ${fuzz_srcs} -lfmt -o ${fuzzer}
    DEPENDS ${fuzz_srcs} ${fuzz_headers}
    COMMENT "Building the RLD reader fuzz target with clang++ (libFuzzer, ASan, UBSan)")
  add_custom_target(rld_reader_fuzz ALL DEPENDS ${fuzzer})

  add_executable(rld_fuzz_seeds write_seeds.cpp)
  target_link_libraries(rld_fuzz_seeds PRIVATE gap8sim_lib)
  add_test(NAME fuzz.rld_reader
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${fuzzer} $<TARGET_FILE:rld_fuzz_seeds>
                   ${CMAKE_CURRENT_BINARY_DIR}/work ${samples_dir} 10)
  set_tests_properties(fuzz.rld_reader PROPERTIES TIMEOUT 120)
else()
  message(STATUS "RLD fuzz target: clang++ with libFuzzer not found (install clang and libclang-rt-14-dev); test skipped")
  add_test(NAME fuzz.rld_reader
           COMMAND sh -c "echo 'SKIPPED: clang++ with -fsanitize=fuzzer (libclang-rt-14-dev) is not installed'; exit 77")
  set_tests_properties(fuzz.rld_reader PROPERTIES SKIP_RETURN_CODE 77)
endif()
