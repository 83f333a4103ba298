# The speed benchmark: a target program and the host tool that times it.
# Not part of the tests; run with `ninja -C build bench` (see bench/README.md).
add_target_program(NAME int_bench SOURCES int_bench.c)
add_target_program(NAME cluster_bench SOURCES cluster_bench.c ${CMAKE_SOURCE_DIR}/examples/matmul/matmul_kernel.S)
add_executable(gap8sim_bench bench_speed.cpp)
target_link_libraries(gap8sim_bench PRIVATE gap8sim_lib)
add_custom_target(bench
  COMMAND gap8sim_bench ${int_bench_ELF} 5
  COMMAND gap8sim_bench ${cluster_bench_ELF} 5
  DEPENDS gap8sim_bench int_bench cluster_bench
  USES_TERMINAL
  COMMENT "Simulator speed: simulated instructions per second of host CPU time, 5 runs each")

# One inference of the smallest and of the largest network (bench/README.md "Network").
add_executable(gap8sim_network_bench network_bench.cpp)
target_link_libraries(gap8sim_network_bench PRIVATE gap8sim_lib)
add_custom_target(bench_network
  COMMAND gap8sim_network_bench resblock 0.125 nobypass 5
  COMMAND gap8sim_network_bench resblock 1.0 bypass 3
  DEPENDS gap8sim_network_bench
  USES_TERMINAL
  COMMENT "Network speed: host time and simulated MIPS of one inference")
# The power sampler's cost (bench/README.md "Power"): the same runs without and with a 64 kSps trace,
# alternating in one process.
add_custom_target(bench_power
  COMMAND gap8sim_network_bench resblock 0.125 nobypass 9 compare
  COMMAND gap8sim_network_bench resblock 1.0 bypass 5 compare
  DEPENDS gap8sim_network_bench
  USES_TERMINAL)
# Reading and deploying DORY's three example networks (bench/README.md "Deploy"): host time, nothing simulated.
add_executable(gap8sim_deploy_bench deploy_bench.cpp)
target_link_libraries(gap8sim_deploy_bench PRIVATE gap8sim_lib)
target_compile_definitions(gap8sim_deploy_bench PRIVATE GAP8SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_custom_target(bench_deploy
  COMMAND gap8sim_deploy_bench 10
  DEPENDS gap8sim_deploy_bench
  USES_TERMINAL
  COMMENT "Reading and deploying a network: host CPU time")
# The sweep benchmark (bench/README.md "Sweep"): the 16-point ResBlock and the 18-point family sweeps.
add_custom_target(bench_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_bench.sh $<TARGET_FILE:gap8sim> 2 ${CMAKE_CURRENT_BINARY_DIR}/sweeps
  DEPENDS gap8sim
  USES_TERMINAL
  COMMENT "Sweep speed: wall and CPU time, points per second")
