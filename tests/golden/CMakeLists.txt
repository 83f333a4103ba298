# The golden per-layer cycle regression (README.md): one test per network, both clock settings each.
add_executable(golden_cycles golden_cycles.cpp)
target_link_libraries(golden_cycles PRIVATE gap8sim_lib fmt::fmt)
target_compile_definitions(golden_cycles PRIVATE GAP8SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Each network in its default deployment style and, as <network>@<style>, in the other one.
foreach(net resblock-g1.0-bypass resblock-g1.0-nobypass resblock-g0.5-bypass resblock-g0.5-nobypass
        resblock-g0.25-bypass resblock-g0.25-nobypass resblock-g0.125-bypass resblock-g0.125-nobypass
        depthwise-g0.125-nobypass resblock-g1.0-bypass@dory-gap8 resblock-g1.0-nobypass@dory-gap8
        resblock-g0.5-bypass@dory-gap8 resblock-g0.5-nobypass@dory-gap8 resblock-g0.25-bypass@dory-gap8
        resblock-g0.25-nobypass@dory-gap8 resblock-g0.125-bypass@dory-gap8 resblock-g0.125-nobypass@dory-gap8
        depthwise-g0.125-nobypass@dory-gap8 PenguiNet_32 Residual_connection_test_1 dscnn_test PenguiNet_32@v3
        Residual_connection_test_1@v3 dscnn_test@v3)
  add_test(NAME golden.${net} COMMAND golden_cycles ${CMAKE_CURRENT_SOURCE_DIR}/network_cycles.txt --network ${net})
  set_tests_properties(golden.${net} PROPERTIES LABELS golden)
endforeach()
# The family through its network files (configs/networks/*.yaml, `gap8sim run --model FILE.yaml`): the same
# deployment image as --network, so the same golden lines.
foreach(net resblock-g1.0-bypass resblock-g0.125-nobypass depthwise-g0.125-nobypass)
  add_test(NAME golden.network_file.${net}
           COMMAND golden_cycles ${CMAKE_CURRENT_SOURCE_DIR}/network_cycles.txt --network ${net}
                   --network-files ${CMAKE_SOURCE_DIR}/configs/networks)
  set_tests_properties(golden.network_file.${net} PROPERTIES LABELS golden)
endforeach()
