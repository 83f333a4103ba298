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
