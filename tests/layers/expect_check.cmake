# Runs cmake/CheckLayers.cmake on one fixture as if it were in FOLDER (declaring USES) and
# expects it to pass (EXPECT=pass) or to fail with a message matching EXPECT.
#   cmake -DROOT=<source dir> -DFOLDER=sim/mem -DUSES=sim/engine -DFILE=<fixture> -DEXPECT=pass|<regex> -P ...
cmake_minimum_required(VERSION 3.25)
execute_process(
  COMMAND ${CMAKE_COMMAND} -DROOT=${ROOT} -DFOLDER=${FOLDER} -DUSES=${USES} -DFILES=${FILE}
          -P ${ROOT}/cmake/CheckLayers.cmake
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "expected the layer check to accept ${FILE}; it said:\n${err}")
  endif()
else()
  if(rc EQUAL 0)
    message(FATAL_ERROR "expected the layer check to refuse ${FILE}; it accepted it")
  endif()
  if(NOT err MATCHES "${EXPECT}")
    message(FATAL_ERROR "the layer check refused ${FILE}, but its message does not match '${EXPECT}':\n${err}")
  endif()
  message(STATUS "refused as expected:\n${err}")
endif()
