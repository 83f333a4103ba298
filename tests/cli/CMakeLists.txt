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
include(${CMAKE_CURRENT_SOURCE_DIR}/kernels_cli.cmake)

# gap8sim trace: option ranges, output checked first, tidy-CSV and .rld refusals (exit 2, file/line/offset).
add_test(NAME cli.trace_errors
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_errors.sh $<TARGET_FILE:gap8sim> ${CMAKE_CURRENT_BINARY_DIR}/trace_errors)

# Bad configuration inputs: exit 2 and a message that names the file (line) or key and the reason.
foreach(case directory missing empty_name endless two_documents deep_flow deep_map icache_line l2_size)
  add_test(NAME cli.config_error.${case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/config_errors.sh $<TARGET_FILE:gap8sim>
                   ${CMAKE_CURRENT_BINARY_DIR}/config_errors/${case} ${case})
endforeach()
