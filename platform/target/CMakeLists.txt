# The target side (BSP): what runs on the simulated GAP8 fabric controller.
# Two runtimes share the printf and string code and differ in their backends:
#   gap8: crt0 for the FC, console on the virtual stdout, exit via SoC ctrl;
#   qemu: crt0 for Linux user mode, console and exit via syscalls.
# Programs use them through add_target_program (cmake/TargetProgram.cmake).
if(NOT GAP8_TARGET_TOOLCHAIN_FOUND)
  return()
endif()

# The gap8 linker script, its memory regions taken from <gap8/memory_map.h>.
set(gap8_ld ${CMAKE_CURRENT_BINARY_DIR}/gap8.ld)
add_custom_command(
  OUTPUT ${gap8_ld}
  COMMAND ${CMAKE_COMMAND} -DCLANG=${GAP8_TARGET_CLANG} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/link.ld.in
          -DOUTPUT=${gap8_ld} -DDEPFILE=${gap8_ld}.d "-DINCLUDE_DIRS=${GAP8_TARGET_INCLUDE_DIRS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/preprocess_ld.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/link.ld.in ${CMAKE_CURRENT_SOURCE_DIR}/preprocess_ld.cmake
  DEPFILE ${gap8_ld}.d
  COMMENT "Generating the gap8 linker script"
  VERBATIM)

set(common_srcs common/printf.c common/string.c common/int64_div.c)
add_target_runtime(NAME gap8
  SOURCES gap8/crt0.S gap8/console.c gap8/cluster.c ${common_srcs}
  LINKER_SCRIPT ${gap8_ld}
  DEFINES GAP8_RUNTIME_GAP8=1)
add_target_runtime(NAME qemu
  SOURCES qemu/crt0.S qemu/console.c ${common_srcs}
  DEFINES GAP8_RUNTIME_QEMU=1)
