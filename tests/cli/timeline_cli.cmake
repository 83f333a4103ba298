# --profile, --vcd, --vcd-signals, --timeline of exec and run: the top functions, the bad options, the files
# of an interrupted run, the per-layer profile of a run.
set(sim $<TARGET_FILE:gap8sim>)
set(matmul ${CMAKE_BINARY_DIR}/examples/matmul.elf)
set(work ${CMAKE_CURRENT_BINARY_DIR}/timeline)
file(MAKE_DIRECTORY ${work})
gap8_cli_expect(cli.exec.profile_top EXIT 0
                MATCH "profile: top functions.*__gap8_cluster_entry +[0-9]+ .*main +[0-9]+ .*mm_2rows_usp"
                COMMAND ${sim} exec ${matmul} --profile ${work}/mm.tsv)
gap8_cli_expect(cli.exec.vcd_signals_unknown EXIT 2
                MATCH "--vcd-signals: unknown VCD signal group \"bogus\" \\(known: all,state,pc,dma,tcdm,barriers,markers,power\\)"
                COMMAND ${sim} exec ${matmul} --vcd ${work}/x.vcd --vcd-signals state,bogus)
gap8_cli_expect(cli.exec.vcd_signals_alone EXIT 2 MATCH "--vcd-signals needs --vcd"
                COMMAND ${sim} exec ${matmul} --vcd-signals pc)
gap8_cli_expect(cli.exec.timeline_unwritable EXIT 2 MATCH "no_such_dir/t.json"
                NO_MATCH "top functions" COMMAND ${sim} exec ${matmul} --timeline ${work}/no_such_dir/t.json)
if(TARGET spin)
  add_test(NAME cli.exec.timeline_interrupt
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/timeline_interrupt.sh ${sim} $<TARGET_PROPERTY:spin,TARGET_ELF>
                   ${work}/interrupt)
  set_tests_properties(cli.exec.timeline_interrupt PROPERTIES LABELS cli TIMEOUT 60)
endif()
# run: the first convolution's rows by function and by region, and the VCD's layer scope.
gap8_cli_expect(cli.run.profile_layers EXIT 0 MATCH "first_conv"
                COMMAND sh -c "${sim} run ${CMAKE_SOURCE_DIR}/configs/runs/tiny-pulp-dronet.yaml --profile ${work}/net.tsv --vcd ${work}/net.vcd --vcd-signals markers,power,barriers >/dev/null && grep -m1 -P '^L0:first_conv\\tcl0\\tfunction\\tpulp_nn_conv_Ho_parallel\\t' ${work}/net.tsv && grep -m1 -P '^L0:first_conv\\tcl0\\tregion\\tmatmul\\t' ${work}/net.tsv && grep -q 'layer \\$end' ${work}/net.vcd")
