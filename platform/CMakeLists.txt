# Host side: the GAP8 description the simulator builds from.
file(GLOB gap8_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gap8/*.cpp)
target_sources(gap8sim_lib PRIVATE ${gap8_srcs})
embed_text_file(TARGET gap8sim_lib FILE ${CMAKE_SOURCE_DIR}/configs/gap8.yaml SYMBOL gap8_default_yaml)

# Target side (BSP) is in target/.
add_subdirectory(target)
