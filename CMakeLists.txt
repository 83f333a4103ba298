cmake_minimum_required(VERSION 3.25)
project(gap8sim VERSION 0.1.0 LANGUAGES CXX)

# The simulator (host side) is C++20; the target programs are built for riscv32
# by Debian's clang and lld through cmake/TargetProgram.cmake.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAP8SIM_BUILD_TESTS "Build the Catch2 tests and the target test programs" ON)

find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
# JSON output of every command (--json): Debian's nlohmann-json3-dev, header-only.
find_package(nlohmann_json 3 REQUIRED)
# SHA-256 of the run files a regression baseline keeps (sim/regress/file_digest.h): Debian's libssl-dev.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# PDF figures (trace plot -o FILE.pdf): the SVG drawn by librsvg onto a cairo PDF surface. Debian's
# librsvg2-dev (which brings libcairo2-dev); rsvg_handle_get_intrinsic_size_in_pixels needs 2.52.
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(RSVG IMPORTED_TARGET librsvg-2.0>=2.52 cairo-pdf)
endif()
if(NOT RSVG_FOUND)
  message(FATAL_ERROR "librsvg-2.0 (>= 2.52) with cairo-pdf was not found through pkg-config: gap8sim "
                      "writes PDF figures with them. Install Debian's pkg-config and librsvg2-dev "
                      "(scripts/deps.sh installs what the build needs).")
endif()

add_compile_options(-Wall -Wextra)

# The sanitizer build (scripts/test.sh --sanitize): the host code with AddressSanitizer and
# UndefinedBehaviorSanitizer, stopping at the first report. The riscv32 target programs are not affected
# (cmake/TargetProgram.cmake compiles them with its own command line).
option(GAP8SIM_SANITIZE "Build the host code with ASan + UBSan, halting on the first error" OFF)
if(GAP8SIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # GCC warns (-Wmaybe-uninitialized) inside libstdc++'s std::variant<std::string> when ASan instruments
  # it; the warning is GCC's documented false positive under -fsanitize=address, not the project's code.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(EmbedFile)
include(EmbedBinary)
include(TargetProgram)
include(Layers)

# One static library per folder, each linking the layers below it (sim/README.md).
add_subdirectory(sim)
add_subdirectory(platform)
add_subdirectory(kernels)
gap8_check_layer_cycles()

# Everything the simulator is made of, for the tests and the benchmark to link as one.
add_library(gap8sim_lib INTERFACE)
get_property(layer_libraries GLOBAL PROPERTY GAP8_LAYER_LIBRARIES)
target_link_libraries(gap8sim_lib INTERFACE ${layer_libraries} gap8_regs fmt::fmt yaml-cpp
  nlohmann_json::nlohmann_json)
target_include_directories(gap8sim_lib INTERFACE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
add_subdirectory(examples)
add_subdirectory(bench)

if(GAP8SIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
