# gap8sim exec: options, exit status, outputs (issue 10's defects 2, 3, 5, 7 and the trace header).
set(sim $<TARGET_FILE:gap8sim>)
set(hello ${CMAKE_BINARY_DIR}/examples/hello.elf)
if(NOT TARGET exit_with_3)
  return() # no riscv32 toolchain: no target programs
endif()
macro(elf var target)
  set(${var} $<TARGET_PROPERTY:${target},TARGET_ELF>)
endmacro()
elf(spin spin)
elf(arch_sig arch_sig)

# Numeric options: zero and negative values are errors that name the option (exit 2).
gap8_cli_expect(cli.exec.max_cycles_zero EXIT 2 MATCH "--max-cycles: '0' is not a whole number >= 1"
                COMMAND ${sim} exec ${spin} --max-cycles 0)
gap8_cli_expect(cli.exec.max_cycles_negative EXIT 2 MATCH "--max-cycles: '-5' is not a whole number >= 1"
                COMMAND ${sim} exec ${spin} --max-cycles -5)
gap8_cli_expect(cli.exec.fc_mhz_zero EXIT 2 MATCH "--fc-mhz: '0' is not a number > 0"
                COMMAND ${sim} exec ${spin} --fc-mhz 0)
gap8_cli_expect(cli.exec.cl_mhz_negative EXIT 2 MATCH "--cl-mhz: '-5' is not a number > 0"
                COMMAND ${sim} exec ${spin} --cl-mhz -5)
gap8_cli_expect(cli.exec.fc_mhz_nan EXIT 2 MATCH "--fc-mhz: 'nan' is not a number > 0"
                COMMAND ${sim} exec ${spin} --fc-mhz nan)
gap8_cli_expect(cli.exec.fc_mhz_out_of_range EXIT 2 MATCH "--fc-mhz clocks.fc_mhz: 5000 is out of range"
                NO_MATCH "-p clocks" COMMAND ${sim} exec ${spin} --fc-mhz 5000)
gap8_cli_expect(cli.exec.max_cycles_one EXIT 4 MATCH "stopped after 14 FC cycles \\(--max-cycles\\)"
                COMMAND ${sim} exec ${spin} --max-cycles 1)

# Exit status: a nonzero exit code never becomes 0, and exit(3) is not an unhandled trap's 3.
gap8_cli_expect(cli.exec.exit_256 EXIT 1 MATCH "exit code +256 \\(soc_ctrl CORESTATUS\\), process status 1"
                COMMAND ${sim} exec $<TARGET_PROPERTY:exit_with_256,TARGET_ELF>)
gap8_cli_expect(cli.exec.exit_3 EXIT 1 MATCH "exit code +3 \\(soc_ctrl CORESTATUS\\), process status 1"
                COMMAND ${sim} exec $<TARGET_PROPERTY:exit_with_3,TARGET_ELF>)
gap8_cli_expect(cli.exec.tohost_256 EXIT 1 MATCH "exit code +256 \\(tohost\\), process status 1"
                COMMAND ${sim} exec $<TARGET_PROPERTY:tohost_exit_256,TARGET_ELF>)
gap8_cli_expect(cli.exec.tohost_3_json EXIT 1 MATCH "\"exit_code\": 3,.*\"status\": 1"
                COMMAND ${sim} exec $<TARGET_PROPERTY:tohost_exit_3,TARGET_ELF> --json)
gap8_cli_expect(cli.exec.exit_42_passes EXIT 42 MATCH "exit code +42 \\(soc_ctrl CORESTATUS\\)\n"
                COMMAND ${sim} exec $<TARGET_PROPERTY:exitcode,TARGET_ELF>)

# Output paths are checked before the run: spin never ends, so a check after the run would time out.
gap8_cli_expect(cli.exec.signature_unwritable EXIT 2
                MATCH "/no/such/dir/out.sig: cannot open for writing: No such file or directory"
                COMMAND ${sim} exec ${arch_sig} --signature /no/such/dir/out.sig)
gap8_cli_expect(cli.exec.trace_unwritable EXIT 2 MATCH "cannot open for writing: No such file or directory"
                COMMAND ${sim} exec ${spin} --trace insn:/no/such/dir/t.trace)
gap8_cli_expect(cli.exec.signature_no_symbols EXIT 2 MATCH "no begin_signature/end_signature symbols"
                COMMAND ${sim} exec ${spin} --signature out.sig)
# A run that ends on --max-cycles keeps its status (4) and still writes the signature it has.
gap8_cli_expect(cli.exec.signature_after_limit EXIT 4 MATCH "stopped after [0-9]+ FC cycles \\(--max-cycles\\)"
                COMMAND ${sim} exec ${arch_sig} --signature limit.sig --max-cycles 10)

# SIGINT / SIGTERM: summary with end interrupted, status 130, whole trace, no .partial.
foreach(sig INT TERM)
  add_test(NAME cli.exec.interrupt_${sig}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh ${sim} ${spin} ${sig}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/interrupt_${sig})
  set_tests_properties(cli.exec.interrupt_${sig} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# One header line for the whole instruction trace (all cores share the file).
add_test(NAME cli.exec.trace_one_header
         COMMAND sh -c "\"$1\" exec \"$2\" --trace insn:\"$3\" >/dev/null 2>&1; n=$(grep -c '^#' \"$3\"); echo \"$n header lines\"; [ \"$n\" = 1 ]"
                 sh ${sim} ${CMAKE_BINARY_DIR}/examples/sync_stress.elf ${CMAKE_CURRENT_BINARY_DIR}/sync_stress.trace)
set_tests_properties(cli.exec.trace_one_header PROPERTIES LABELS cli)

# Any other command: a signal removes the .partial it was writing and exits 130.
add_test(NAME cli.interrupt_writer
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_writer.sh ${sim} ${CMAKE_CURRENT_BINARY_DIR}/work/interrupt_writer)
set_tests_properties(cli.interrupt_writer PROPERTIES LABELS cli TIMEOUT 60)

# infer --dump-layers: the folder and each file through AtomicFile, errors with the reason.
gap8_cli_expect(cli.infer_dump_not_a_folder EXIT 2
                MATCH "--dump-layers .*/exec_tests.cmake: cannot create the folder: (Not a directory|File exists)"
                COMMAND ${sim} infer --gamma 0.125 --no-bypass --dump-layers ${CMAKE_CURRENT_SOURCE_DIR}/exec_tests.cmake)

# --regions: cycles by code region (sim/core/README.md) in the summary and --json; a bad spec is exit 2.
# (CMake lists are ';'-separated: the regions come in one --regions each here.)
set(regions --regions compute=rg_compute,rg_leaf --regions wait=gap8_cl_team_barrier,gap8_dma_wait
            --regions dma=gap8_dma_l2_to_l1)
elf(code_regions code_regions)
gap8_cli_expect(cli.exec.regions_summary EXIT 0
                MATCH "code regions +other [0-9]+, compute 0, wait 0, dma 0\n.*  cl1  regions  other [0-9]+, compute [1-9][0-9]*, wait [1-9][0-9]*, dma 0\n"
                COMMAND ${sim} exec ${code_regions} ${regions})
gap8_cli_expect(cli.exec.regions_json EXIT 0 MATCH "\"code_regions\": {\n +\"other\": [0-9]+,\n +\"compute\": [1-9]"
                COMMAND ${sim} exec ${code_regions} ${regions} --json)
gap8_cli_expect(cli.exec.regions_none EXIT 0 NO_MATCH "region" COMMAND ${sim} exec ${code_regions})
gap8_cli_expect(cli.exec.regions_bad EXIT 2 MATCH "--regions: code region \"compute\": expected NAME=PREFIX"
                COMMAND ${sim} exec ${code_regions} --regions compute)
