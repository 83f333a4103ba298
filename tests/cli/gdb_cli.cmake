# --gdb on exec and run, with Debian's gdb-multiarch in batch mode (sim/debug/README.md). Each session test
# fails, not hangs, if the server never answers (timeouts in gdb_lib.sh) and skips without gdb-multiarch.
if(NOT TARGET matmul OR NOT TARGET dronet_runner)
  return() # no riscv32 toolchain: no target programs
endif()
elf(gdb_matmul matmul)
elf(gdb_hello hello)
add_test(NAME cli.gdb.exec_session
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gdb_exec_session.sh ${sim} ${gdb_matmul}
                 ${CMAKE_CURRENT_BINARY_DIR}/work/gdb_exec_session)
add_test(NAME cli.gdb.malformed_then_session
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gdb_malformed.sh ${sim} ${gdb_hello}
                 ${CMAKE_CURRENT_BINARY_DIR}/work/gdb_malformed)
add_test(NAME cli.gdb.run_session
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gdb_run_session.sh ${sim} $<TARGET_PROPERTY:dronet_runner,TARGET_ELF>
                 ${CMAKE_SOURCE_DIR}/configs/runs/tiny-pulp-dronet.yaml ${CMAKE_CURRENT_BINARY_DIR}/work/gdb_run_session)
add_test(NAME cli.gdb.kill
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gdb_kill.sh ${sim} ${gdb_matmul} ${CMAKE_CURRENT_BINARY_DIR}/work/gdb_kill)
set_tests_properties(cli.gdb.exec_session cli.gdb.malformed_then_session cli.gdb.run_session cli.gdb.kill
                     PROPERTIES LABELS "cli;gdb" TIMEOUT 300 SKIP_RETURN_CODE 77)
gap8_cli_expect(cli.gdb.bad_port EXIT 2 MATCH "--gdb '70000' is not \\[HOST:\\]PORT"
                COMMAND ${sim} exec ${gdb_hello} --gdb 70000)
gap8_cli_expect(cli.gdb.bad_host EXIT 2 MATCH "--gdb no.such.host.invalid:1234: cannot listen there"
                COMMAND ${sim} exec ${gdb_hello} --gdb no.such.host.invalid:1234)
gap8_cli_expect(cli.gdb.help_exec EXIT 0 MATCH "on 127.0.0.1 unless HOST is" COMMAND ${sim} exec --help)
gap8_cli_expect(cli.gdb.help_run EXIT 0 MATCH "on 127.0.0.1 unless HOST is" COMMAND ${sim} run --help)
add_test(NAME cli.gdb.interrupt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gdb_interrupt.sh ${sim} ${spin} ${CMAKE_CURRENT_BINARY_DIR}/work/gdb_interrupt)
set_tests_properties(cli.gdb.interrupt PROPERTIES LABELS "cli;gdb" TIMEOUT 120)
elf(gdb_exit_with_3 exit_with_3)
add_test(NAME cli.gdb.exit_code
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gdb_exit_code.sh ${sim} ${gdb_exit_with_3}
                 ${CMAKE_CURRENT_BINARY_DIR}/work/gdb_exit_code)
set_tests_properties(cli.gdb.exit_code PROPERTIES LABELS "cli;gdb" TIMEOUT 120 SKIP_RETURN_CODE 77)
elf(gdb_illegal illegal)
add_test(NAME cli.gdb.fault
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gdb_fault.sh ${sim} ${gdb_illegal} ${CMAKE_CURRENT_BINARY_DIR}/work/gdb_fault)
set_tests_properties(cli.gdb.fault PROPERTIES LABELS "cli;gdb" TIMEOUT 120 SKIP_RETURN_CODE 77)
