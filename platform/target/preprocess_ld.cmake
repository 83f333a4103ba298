# cmake -DCLANG=<clang> -DINPUT=<link.ld.in> -DOUTPUT=<link.ld> -DDEPFILE=<d>
#       -DINCLUDE_DIRS=<dir;dir> -P preprocess_ld.cmake
# Runs the C preprocessor over a linker script, then drops the C integer
# suffixes (0x1C000000u -> 0x1C000000) that memory_map.h's macros carry and
# that the linker-script parser rejects.
foreach(var CLANG INPUT OUTPUT DEPFILE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "preprocess_ld.cmake: -D${var}=... is required")
  endif()
endforeach()

set(include_flags)
foreach(dir IN LISTS INCLUDE_DIRS)
  list(APPEND include_flags "-I${dir}")
endforeach()

execute_process(
  COMMAND ${CLANG} -E -P -x c -DGAP8_LINKER_SCRIPT ${include_flags} -MD -MF ${DEPFILE} -MT ${OUTPUT} ${INPUT}
  OUTPUT_VARIABLE text
  ERROR_VARIABLE errors
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "preprocessing ${INPUT} failed:\n${errors}")
endif()

string(REGEX REPLACE "([^A-Za-z0-9_])(0[xX][0-9a-fA-F]+|[0-9]+)[uUlL]+" "\\1\\2" text "${text}")
file(WRITE ${OUTPUT}.tmp "${text}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
