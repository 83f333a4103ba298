find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB unit_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(gap8sim_tests main.cpp ${unit_srcs})
target_link_libraries(gap8sim_tests PRIVATE gap8sim_lib Catch2::Catch2)
# Tests find the project and the build through these.
target_compile_definitions(gap8sim_tests PRIVATE
  GAP8SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GAP8SIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
# catch_discover_tests registers each test under its name, and CMake splits a name at ';': CTest then runs a
# filter that matches no test, which Catch reports as a pass. No test name may hold one (checked here, the
# first and a continued second string of the name).
foreach(src IN LISTS unit_srcs)
  file(READ ${src} text)
  string(REGEX MATCHALL "TEST_CASE\\(\"[^\"]*;[^\"]*\"|TEST_CASE\\(\"[^\"]*\"[ \n]*\"[^\"]*;" bad "${text}")
  if(bad)
    message(FATAL_ERROR "${src}: a Catch test name with ';' is never run by CTest (catch_discover_tests splits "
                        "it); use ',' instead: ${bad}")
  endif()
endforeach()
catch_discover_tests(gap8sim_tests)

add_subdirectory(programs)
add_subdirectory(diff)
# The fuzz targets are sanitized builds of their own; the sanitizer build of the suite leaves them out.
if(NOT GAP8SIM_SANITIZE)
  add_subdirectory(fuzz)
endif()
add_subdirectory(cli)
add_subdirectory(examples)
add_subdirectory(layers)
add_subdirectory(golden)
add_subdirectory(power)
add_subdirectory(kernels)
