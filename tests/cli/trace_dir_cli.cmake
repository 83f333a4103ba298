# `run --trace-dir`: the set is whole or absent under signals and under a second run, and what cannot be
# written is refused before the simulation (traces/README.md, "What a trace folder promises").
set(sim $<TARGET_FILE:gap8sim>)

# 20 signals at random moments, most while the files are written (trace_dir_signals.sh: the counts).
add_test(NAME cli.trace_dir.signals
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_dir_signals.sh ${sim} ${CMAKE_CURRENT_BINARY_DIR}/work/trace_dir_signals 20 3)
set_tests_properties(cli.trace_dir.signals PROPERTIES LABELS "cli;power" TIMEOUT 600)
# 5 forced overlaps of two runs on one folder.
add_test(NAME cli.trace_dir.overlap
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_dir_overlap.sh ${sim} ${CMAKE_CURRENT_BINARY_DIR}/work/trace_dir_overlap 5 3)
set_tests_properties(cli.trace_dir.overlap PROPERTIES LABELS "cli;power" TIMEOUT 600)
# The checks before the run, devices and FIFOs in place, planted links, memory exhaustion.
add_test(NAME cli.trace_dir.checks
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_dir_checks.sh ${sim} ${CMAKE_CURRENT_BINARY_DIR}/work/trace_dir_checks)
set_tests_properties(cli.trace_dir.checks PROPERTIES LABELS "cli;power" TIMEOUT 300)
