# The gap8sim commands run as a user runs them.
if(NOT TARGET gap8sim)
  return()
endif()

add_test(NAME cli.trace_pipeline
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_pipeline.sh $<TARGET_FILE:gap8sim> ${CMAKE_CURRENT_BINARY_DIR}/trace)

add_test(NAME cli.plan_all COMMAND gap8sim plan --all)
set_tests_properties(cli.plan_all PROPERTIES PASS_REGULAR_EXPRESSION "resblock-g0.125-nobypass +0.125 +no +9 +1496928 +6276")

add_test(NAME cli.infer_synthetic COMMAND gap8sim infer --network resblock --gamma 0.125 --no-bypass --json)
set_tests_properties(cli.infer_synthetic PROPERTIES PASS_REGULAR_EXPRESSION "\"collision_probability\"")

add_test(NAME cli.unknown_config_key COMMAND gap8sim print-config -p fc.timing.mulh=6)
set_tests_properties(cli.unknown_config_key PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.unknown_config_key_message COMMAND gap8sim print-config -p fc.timing.mulh=6)
set_tests_properties(cli.unknown_config_key_message PROPERTIES
                     PASS_REGULAR_EXPRESSION "-p fc.timing.mulh: unknown key \\(did you mean fc.timing.mulh_cycles\\?\\)")

# The one shell helper of these tests: exit status and output (expect_output.sh), `${gap8_expect} STATUS REGEX
# COMMAND...`; set once, here, before any file that uses it is included.
set(gap8_expect sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.sh)
add_test(NAME cli.expect_output COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/expect_output_check.sh
                                        ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.sh)

# gap8_cli_expect(NAME EXIT code [MATCH regex] [NO_MATCH regex] COMMAND args...): runs gap8sim (or any
# command) and checks the exit code and the combined stdout+stderr (expect.cmake).
function(gap8_cli_expect name)
  cmake_parse_arguments(E "" "EXIT;MATCH;NO_MATCH" "COMMAND" ${ARGN})
  list(JOIN E_COMMAND "|" cmd)
  set(defs -DCMD=${cmd} -DEXIT=${E_EXIT} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  if(DEFINED E_MATCH)
    list(APPEND defs "-DMATCH=${E_MATCH}")
  endif()
  if(DEFINED E_NO_MATCH)
    list(APPEND defs "-DNO_MATCH=${E_NO_MATCH}")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(${name} PROPERTIES LABELS cli)
endfunction()

include(exec_tests.cmake)
if(TARGET int_bench)
  include(${CMAKE_CURRENT_SOURCE_DIR}/block_loop_cli.cmake)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/gdb_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/kernels_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/input_once_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/deploy_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/opp_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/trace_plot_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/timeline_cli.cmake)

# gap8sim trace: option ranges, output checked first, tidy-CSV and .rld refusals (exit 2, file/line/offset).
add_test(NAME cli.trace_errors
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_errors.sh $<TARGET_FILE:gap8sim> ${CMAKE_CURRENT_BINARY_DIR}/trace_errors)
add_test(NAME cli.trace.rld_header_bounds
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/rld_header_bounds.sh $<TARGET_FILE:gap8sim>
                 ${CMAKE_CURRENT_BINARY_DIR}/rld_header_bounds)

# gap8sim trace compare: offset, gain and a dropped edge recovered from files; cross-correlation; the errors.
add_executable(make_compare_traces make_compare_traces.cpp ${CMAKE_SOURCE_DIR}/tests/support/run_like_trace.cpp)
target_link_libraries(make_compare_traces PRIVATE gap8sim_lib)
add_test(NAME cli.trace_compare
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_compare.sh $<TARGET_FILE:gap8sim>
                 $<TARGET_FILE:make_compare_traces> ${CMAKE_CURRENT_BINARY_DIR}/trace_compare)

# A run's trace against itself at 1 and 16 kSps: every layer matched or named, the same labels in every file;
# the run's warning for layers shorter than a sample; a sample file against a run warns.
add_test(NAME cli.trace_frames
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_frames.sh $<TARGET_FILE:gap8sim>
                 ${CMAKE_CURRENT_BINARY_DIR}/trace_frames)
add_test(NAME cli.trace_markers
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_markers.sh $<TARGET_FILE:gap8sim>
                 ${CMAKE_CURRENT_BINARY_DIR}/trace_markers ${CMAKE_SOURCE_DIR}/data)

# Bad configuration inputs: exit 2 and a message that names the file (line) or key and the reason.
foreach(case directory missing empty_name endless two_documents deep_flow deep_map icache_line l2_size)
  add_test(NAME cli.config_error.${case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/config_errors.sh $<TARGET_FILE:gap8sim>
                   ${CMAKE_CURRENT_BINARY_DIR}/config_errors/${case} ${case})
endforeach()

# Issue 10: bad input files and guest faults, each with its exit code and a message that says what happened.
set(work ${CMAKE_CURRENT_BINARY_DIR}/issue10)
file(MAKE_DIRECTORY ${work})
# An ELF "file" that is not a regular file is refused, not read (it would never end, or block).
add_test(NAME cli.elf_dev_zero COMMAND ${gap8_expect} 2 "/dev/zero: a character device, not a regular file"
                                       $<TARGET_FILE:gap8sim> exec /dev/zero)
add_test(NAME cli.elf_fifo
         COMMAND ${gap8_expect} 2 "elf.fifo: a FIFO \\(named pipe\\), not a regular file" sh -c
                 "rm -f ${work}/elf.fifo && mkfifo ${work}/elf.fifo && exec $<TARGET_FILE:gap8sim> exec ${work}/elf.fifo")
# A (sparse) file past the 64 MiB bound is refused before it is read.
add_test(NAME cli.elf_too_long
         COMMAND ${gap8_expect} 2 "big.elf: the file is longer than 67108864 bytes \\(64 MiB\\)" sh -c
                 "truncate -s 65M ${work}/big.elf && exec $<TARGET_FILE:gap8sim> exec ${work}/big.elf")
set_tests_properties(cli.elf_dev_zero cli.elf_fifo cli.elf_too_long PROPERTIES TIMEOUT 20)

if(GAP8_TARGET_TOOLCHAIN_FOUND)
  # Mapped, but not writable: the fault says what is there.
  add_test(NAME cli.fault_rom_store
           COMMAND ${gap8_expect} 3 "address: +0x1a000010 is in rom, which is read-only"
                   $<TARGET_FILE:gap8sim> exec $<TARGET_PROPERTY:rom_store,TARGET_ELF>)
  add_test(NAME cli.fault_bootaddr_missing_core
           COMMAND ${gap8_expect} 3 "is BOOTADDR of cluster core 5, and the cluster has 4 cores \\(cluster.cores\\): no such core"
                   $<TARGET_FILE:gap8sim> exec $<TARGET_PROPERTY:bootaddr_store,TARGET_ELF> -p cluster.cores=4)
  # tohost where nothing is mapped: refused at load time, naming the file, the address and the memories.
  add_test(NAME cli.tohost_not_in_ram
           COMMAND ${gap8_expect} 2 "tohost_unmapped.elf: symbol tohost at 0x30000000 is not in a writable RAM.*l2 0x1c000000\\.\\.0x1c080000"
                   $<TARGET_FILE:gap8sim> exec $<TARGET_PROPERTY:tohost_unmapped,TARGET_ELF>)
  # A bad DMA command is a guest fault: exit 3, the core, the pc of the store and the reason, the summary.
  add_test(NAME cli.fault_dma_command
           COMMAND ${gap8_expect} 3 "cl0 stopped on a request the dma refused \\(a guest fault\\) at pc 0x[0-9a-f]{8}.*reason: +mchan channel 0: L1 range 0x1000fff8 \\+ 16 bytes is outside the TCDM"
                   $<TARGET_FILE:gap8sim> exec $<TARGET_PROPERTY:dma_faults,TARGET_ELF>)
  add_test(NAME cli.fault_dma_command_summary
           COMMAND ${gap8_expect} 3 "exit code +none: the run ended on a request a device refused.*dma +0 transfers"
                   $<TARGET_FILE:gap8sim> exec $<TARGET_PROPERTY:dma_faults,TARGET_ELF>)
  # L3 through the uDMA: the FC's round trip exits 0; an L3 range past the HyperRAM is a device fault (exit 3).
  add_test(NAME cli.hyperram_roundtrip
           COMMAND ${gap8_expect} 0 "tx 9728 bytes to L3 0x1000: [0-9]+ cycles.*rx 9728 bytes from L3 0x1000: [0-9]+ cycles.*bytes ok"
                   $<TARGET_FILE:gap8sim> exec $<TARGET_PROPERTY:hyperram,TARGET_ELF>)
  add_test(NAME cli.fault_udma_l3_range
           COMMAND ${gap8_expect} 3 "fc stopped on a request the udma refused \\(a guest fault\\) at pc 0x[0-9a-f]{8}.*reason: +HyperBus RX \\(L3 -> L2\\): L3 range 0x007ffff8 \\+ 16 bytes is outside the HyperRAM"
                   $<TARGET_FILE:gap8sim> exec $<TARGET_PROPERTY:hyperram_l3_fault,TARGET_ELF>)
  add_test(NAME cli.fault_dma_command_json
           COMMAND ${gap8_expect} 3 "\"end\": \"fault\".*\"fault\": \\{ *\"cause\": \"dma\".*\"core\": \"cl0\""
                   sh -c "$<TARGET_FILE:gap8sim> exec $<TARGET_PROPERTY:dma_faults,TARGET_ELF> --json > ${work}/dma.json; rc=\$?; cat ${work}/dma.json; exit \$rc")
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/network_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/model_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/power_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/trace_dir_cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmdline_cli.cmake)

# gap8sim regress (sim/regress/README.md): record and check on the tiny network and DORY's residual test (an
# override that moves cycles fails, naming the run and the layer; JUnit well-formed, counted), tolerances at
# work, the refusals (vacuous passes, bad baselines, changed run files), and a run that fails now.
add_test(NAME cli.regress.record_check
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/regress_record_check.sh $<TARGET_FILE:gap8sim> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/regress_record_check)
add_test(NAME cli.regress.tolerance
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/regress_tolerance.sh $<TARGET_FILE:gap8sim>
                 ${CMAKE_CURRENT_BINARY_DIR}/regress_tolerance)
add_test(NAME cli.regress.errors
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/regress_errors.sh $<TARGET_FILE:gap8sim>
                 ${CMAKE_CURRENT_BINARY_DIR}/regress_errors)
add_test(NAME cli.regress.run_fails
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/regress_run_fails.sh $<TARGET_FILE:gap8sim>
                 ${CMAKE_SOURCE_DIR}/data/dory-examples ${CMAKE_CURRENT_BINARY_DIR}/regress_run_fails)
set_tests_properties(cli.regress.record_check cli.regress.tolerance cli.regress.errors cli.regress.run_fails
                     PROPERTIES LABELS cli)

include(${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.cmake)
