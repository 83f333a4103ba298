# The golden per-layer cycle regression (README.md): the baseline baseline.json of the run files runs/*.yaml,
# checked by `gap8sim regress check`, one test per network (both clock settings each), so that ctest -j spreads
# them. Each network in its default deployment style and, as <network>@<style>, in the other one.
if(NOT TARGET gap8sim)
  return()
endif()
foreach(net resblock-g1.0-bypass resblock-g1.0-nobypass resblock-g0.5-bypass resblock-g0.5-nobypass
        resblock-g0.25-bypass resblock-g0.25-nobypass resblock-g0.125-bypass resblock-g0.125-nobypass
        depthwise-g0.125-nobypass resblock-g1.0-bypass@dory-gap8 resblock-g1.0-nobypass@dory-gap8
        resblock-g0.5-bypass@dory-gap8 resblock-g0.5-nobypass@dory-gap8 resblock-g0.25-bypass@dory-gap8
        resblock-g0.25-nobypass@dory-gap8 resblock-g0.125-bypass@dory-gap8 resblock-g0.125-nobypass@dory-gap8
        depthwise-g0.125-nobypass@dory-gap8 PenguiNet_32 Residual_connection_test_1 dscnn_test PenguiNet_32@v3
        Residual_connection_test_1@v3 dscnn_test@v3)
  add_test(NAME golden.${net} COMMAND gap8sim regress check ${CMAKE_CURRENT_SOURCE_DIR}/baseline.json
                                      --run ${net}.fc50-cl100 --run ${net}.fc250-cl175)
  set_tests_properties(golden.${net} PROPERTIES LABELS golden)
endforeach()
# The family through its network files (configs/networks/*.yaml, `gap8sim run --model FILE.yaml`): the same
# deployment image as the network's block, gamma and by-pass, so the same numbers (README.md).
foreach(net resblock-g1.0-bypass resblock-g0.125-nobypass depthwise-g0.125-nobypass)
  add_test(NAME golden.network_file.${net}
           COMMAND gap8sim regress check ${CMAKE_CURRENT_SOURCE_DIR}/baseline.json --run ${net}.netfile.*)
  set_tests_properties(golden.network_file.${net} PROPERTIES LABELS golden)
endforeach()
# Every run file of runs/ is in the baseline and every run of the baseline has its file: the set cannot drift
# from what make_runs.sh writes.
add_test(NAME golden.runs_complete
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/runs_complete.sh ${CMAKE_CURRENT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/runs_complete)
set_tests_properties(golden.runs_complete PROPERTIES LABELS golden)
