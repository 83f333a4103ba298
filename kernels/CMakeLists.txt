# Host side of the CNN workload, compiled into gap8sim_lib: network definitions (net/), their parameters
# (weights/), the exact int8 reference (ref/) and the planner (plan/).
foreach(dir net weights ref plan)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  target_sources(gap8sim_lib PRIVATE ${srcs})
endforeach()
