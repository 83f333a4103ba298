# Runs `gap8sim exec PROG --signature OUT` and compares OUT with EXPECTED byte for byte.
# -D SIM=... -D PROG=... -D OUT=... -D EXPECTED=...
execute_process(COMMAND ${SIM} exec ${PROG} --signature ${OUT} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gap8sim exited with ${rc}:\n${err}")
endif()
file(READ ${OUT} actual)
file(READ ${EXPECTED} expected)
if(NOT actual STREQUAL expected)
  message(FATAL_ERROR "signature differs from ${EXPECTED}:\n--- actual ---\n${actual}--- expected ---\n${expected}")
endif()
message(STATUS "signature matches ${EXPECTED}")
