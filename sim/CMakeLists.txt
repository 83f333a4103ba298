# Each folder adds its own sources to gap8sim_lib; the CLI is the executable.
foreach(dir engine isa core mem dma periph cluster loader config trace)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  target_sources(gap8sim_lib PRIVATE ${srcs})
endforeach()

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(gap8sim ${cli_srcs})
target_link_libraries(gap8sim PRIVATE gap8sim_lib Boost::program_options)
