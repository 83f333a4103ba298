# One library per folder, bottom layer first; USES lists the folders each may include
# (sim/README.md draws the diagram). An include of any other folder fails the build.
gap8_layer(sim/engine)
gap8_layer(sim/config LIBS fmt::fmt yaml-cpp)
gap8_layer(sim/loader LIBS fmt::fmt)
gap8_layer(sim/mem USES sim/engine LIBS fmt::fmt)
gap8_layer(sim/isa USES sim/mem LIBS fmt::fmt)
gap8_layer(sim/core USES sim/engine sim/isa sim/mem LIBS fmt::fmt)
gap8_layer(sim/periph USES sim/engine sim/mem LIBS gap8_regs)
gap8_layer(sim/dma USES sim/engine sim/mem LIBS fmt::fmt)
gap8_layer(sim/udma USES sim/engine sim/mem LIBS fmt::fmt gap8_regs)
gap8_layer(sim/cluster USES sim/core sim/dma sim/engine sim/mem sim/periph LIBS fmt::fmt gap8_regs)
# The power model reads the activity registry; its coefficients are configs/power/gap8.yaml, built in.
gap8_layer(sim/power USES sim/config sim/engine sim/isa LIBS fmt::fmt)
embed_text_file(TARGET sim_power FILE ${CMAKE_SOURCE_DIR}/configs/power/gap8.yaml SYMBOL power_default_yaml)
# The trace file formats (.rld, the CSVs, SVG) and their analysis depend on nothing of the simulator;
# producing a run's traces (the power trace set, the instruction trace) is sim/tracing, above them.
gap8_layer(sim/trace LIBS fmt::fmt)
# PDF figures: librsvg and cairo, for pdf_figure.cpp alone (private: their include paths stay out of the
# other targets' command lines). Their headers only: pdf_figure.cpp loads librsvg on the first PDF
# (dlopen), so that a process that writes none does not link ~40 shared libraries at start-up.
target_include_directories(sim_trace PRIVATE $<TARGET_PROPERTY:PkgConfig::RSVG,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(sim_trace PRIVATE $<TARGET_PROPERTY:PkgConfig::RSVG,INTERFACE_COMPILE_OPTIONS>)
target_compile_definitions(sim_trace PRIVATE GAP8_LIBRSVG_SONAME="librsvg-2.so.2")
target_link_libraries(sim_trace PRIVATE ${CMAKE_DL_LIBS})
gap8_layer(sim/tracing USES sim/core sim/engine sim/isa sim/loader sim/trace LIBS fmt::fmt)
# Where the cycles went (--profile): per core, function, call stack and layer, from the tracing loop.
gap8_layer(sim/profile USES sim/cluster sim/core sim/engine sim/isa sim/loader sim/mem platform/gap8 LIBS fmt::fmt)
# The timelines (--vcd for GTKWave, --timeline for Perfetto), streamed from the cores, observers and a hook.
gap8_layer(sim/timeline USES sim/cluster sim/core sim/dma sim/engine sim/isa sim/loader sim/mem sim/periph
           sim/power sim/profile sim/udma platform/gap8 LIBS fmt::fmt nlohmann_json::nlohmann_json)

# GDB on the simulated SoC (sim/debug/README.md): the remote serial protocol on Boost.Asio, its I/O on a
# thread of its own; every core a thread.
find_package(Threads REQUIRED)
gap8_layer(sim/debug USES platform/gap8 sim/cluster sim/core sim/engine sim/isa sim/mem
           LIBS fmt::fmt Boost::headers Threads::Threads)

# A simulation as a caller asks for it (sim/session/README.md): exec of an ELF, run of a network, their
# reports and the run file; the command line and the tests call it.
gap8_layer(sim/session USES sim/config sim/core sim/debug sim/engine sim/isa sim/loader sim/mem sim/power sim/profile sim/timeline sim/trace sim/tracing platform/gap8
           kernels/net kernels/plan kernels/ref kernels/onnx kernels/netfile kernels/weights kernels/run
           LIBS fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)

# Design-space sweeps (sim/sweep/README.md): the sweep file, its points, sharding, the runner that starts
# one `gap8sim run` per point, the results files, merge and the Pareto plot.
gap8_layer(sim/sweep USES sim/config sim/power sim/session sim/trace platform/gap8 kernels/net kernels/plan
           kernels/deploy kernels/run LIBS fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)

# The cycle regression (sim/regress/README.md): the baseline file, the comparison, tolerances, JUnit; the
# run files' paths and content hashes (OpenSSL's libcrypto for SHA-256). `gap8sim regress` runs the runs.
gap8_layer(sim/regress USES sim/config sim/session kernels/run platform/gap8
           LIBS fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto)

# The CLI is the executable, on top of everything: it parses, calls sim/session and prints.
set(cli_uses sim/config sim/engine sim/isa sim/mem sim/loader sim/power sim/trace sim/tracing sim/session sim/regress sim/sweep platform/gap8
    kernels/net kernels/plan kernels/ref kernels/onnx kernels/netfile kernels/weights kernels/run)
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(gap8sim ${cli_srcs})
foreach(use IN LISTS cli_uses)
  gap8_layer_target(dep ${use})
  target_link_libraries(gap8sim PRIVATE ${dep})
endforeach()
target_link_libraries(gap8sim PRIVATE fmt::fmt nlohmann_json::nlohmann_json Boost::program_options)
gap8_check_layers(gap8sim sim/cli USES ${cli_uses})

# The build's version and commit (sim/cli/build_info.h): the file is regenerated at every build and rewritten
# only when the commit changes, so that a new commit recompiles it alone and relinks.
set(build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(gap8sim_build_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${build_info_cpp}
                          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/BuildCommit.cmake
                  BYPRODUCTS ${build_info_cpp} VERBATIM)
add_library(gap8sim_build_info STATIC ${build_info_cpp})
add_dependencies(gap8sim_build_info gap8sim_build_commit)
target_include_directories(gap8sim_build_info PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(gap8sim_build_info PUBLIC nlohmann_json::nlohmann_json)
target_link_libraries(gap8sim PRIVATE gap8sim_build_info)

