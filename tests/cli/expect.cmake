# cmake -DCMD=<cmd|args...> -DEXIT=<code> [-DMATCH=<regex>] [-DNO_MATCH=<regex>] [-DWORK_DIR=<dir>]
#       -P expect.cmake
# Runs CMD ('|'-separated) in WORK_DIR and checks its exit code, and that its stdout and stderr together
# match MATCH and do not match NO_MATCH: one CLI behaviour per test, with the output shown on failure.
cmake_minimum_required(VERSION 3.25)
string(REPLACE "|" ";" CMD "${CMD}")
if(NOT DEFINED WORK_DIR)
  set(WORK_DIR .)
endif()
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${CMD} WORKING_DIRECTORY ${WORK_DIR} OUTPUT_VARIABLE out ERROR_VARIABLE err
                RESULT_VARIABLE rc TIMEOUT 120)
set(all "${out}${err}")
if(NOT rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXIT}\n--- output ---\n${all}")
endif()
if(DEFINED MATCH AND NOT all MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}'\n--- output ---\n${all}")
endif()
if(DEFINED NO_MATCH AND all MATCHES "${NO_MATCH}")
  message(FATAL_ERROR "output matches '${NO_MATCH}'\n--- output ---\n${all}")
endif()
