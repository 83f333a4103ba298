# gap8sim sweep, sweep merge and sweep plot on a small sweep of the smallest network (tests/cli/sweep.sh).
find_program(GNU_PARALLEL parallel REQUIRED)
foreach(case resume failed_point interrupt parallel_shards merge_refuses errors plot)
  add_test(NAME cli.sweep.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:gap8sim> ${case}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep-${case})
endforeach()
set_tests_properties(cli.sweep.parallel_shards cli.sweep.interrupt PROPERTIES PROCESSORS 2)
