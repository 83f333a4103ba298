# The command line never guesses: no option prefixes, one line for an unknown option, --version and the
# reports' "gap8sim" fields, --quiet, the top-level help, empty paths and FIFOs refused, the L1 budget's
# range and origin, --regions that match nothing, and the HyperRAM's host memory.
set(sim $<TARGET_FILE:gap8sim>)
set(run_files ${CMAKE_CURRENT_SOURCE_DIR}/run_files)
set(cmdline_work ${CMAKE_CURRENT_BINARY_DIR}/cmdline)
file(MAKE_DIRECTORY ${cmdline_work})

# No abbreviations: exec's `--trace insn:FILE` given to run is not --trace-dir (it made a folder of that name).
add_test(NAME cli.cmdline.no_prefix_guessing
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/no_guessing.sh ${sim} ${cmdline_work}/no_guessing)
# An unknown option: one line, the nearest option, where the list is (not the whole usage).
gap8_cli_expect(cli.cmdline.unknown_option_one_line EXIT 2
                MATCH "^gap8sim run: unrecognised option '--netwrk' \\(did you mean --network\\?\\); 'gap8sim run --help' lists the options\n$"
                COMMAND ${sim} run --netwrk resblock)
gap8_cli_expect(cli.cmdline.unknown_option_with_value EXIT 2
                MATCH "^gap8sim exec: unrecognised option '--max-cycle=5' \\(did you mean --max-cycles\\?\\); 'gap8sim exec --help' lists the options\n$"
                COMMAND ${sim} exec --max-cycle=5 prog.elf)
gap8_cli_expect(cli.cmdline.unknown_option_subcommand EXIT 2
                MATCH "^gap8sim trace: unrecognised option '--jsn' \\(did you mean --json\\?\\); 'gap8sim trace info --help' lists the options\n$"
                COMMAND ${sim} trace info x.rld --jsn)
gap8_cli_expect(cli.cmdline.unknown_option_far EXIT 2
                MATCH "^gap8sim plan: unrecognised option '--xyzzy'; 'gap8sim plan --help' lists the options\n$"
                COMMAND ${sim} plan --xyzzy)

# --version, and the same in every report.
string(REPLACE "." "\\." version_re ${PROJECT_VERSION})
gap8_cli_expect(cli.cmdline.version EXIT 0
                MATCH "^gap8sim ${version_re} \\(commit ([0-9a-f]+(-dirty)?|unknown)\\)\n$"
                COMMAND ${sim} --version)
# The commit file is rewritten only when the commit changes; "unknown" outside git.
add_test(NAME cli.cmdline.build_commit_script
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/build_commit.sh ${CMAKE_COMMAND}
                 ${CMAKE_SOURCE_DIR}/cmake/BuildCommit.cmake ${cmdline_work}/build_commit)

# The top-level help lists every command, and "options every command takes" holds for every command.
gap8_cli_expect(cli.cmdline.help_lists_trace_compare EXIT 0
                MATCH "trace info\\|convert\\|plot\\|synth\\|compare"
                COMMAND ${sim} --help)
add_test(NAME cli.cmdline.common_options
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/common_options.sh ${sim})

# --quiet silences the warnings, never an error.
gap8_cli_expect(cli.cmdline.warns_without_quiet EXIT 0 MATCH "gap8sim: warning: cluster at 100 MHz is above"
                COMMAND ${sim} run --opp energy-efficient --print-config)
gap8_cli_expect(cli.cmdline.quiet EXIT 0 NO_MATCH "warning"
                COMMAND ${sim} run --opp energy-efficient --print-config --quiet)
gap8_cli_expect(cli.cmdline.quiet_short EXIT 0 NO_MATCH "warning"
                COMMAND ${sim} plan -q --opp energy-efficient --print-config)
gap8_cli_expect(cli.cmdline.quiet_keeps_errors EXIT 2
                MATCH "^gap8sim run: --cores: '0' is not a whole number from 1 to 8\n"
                COMMAND ${sim} run --quiet --opp energy-efficient --cores 0)

# Empty paths are mistakes, not defaults; a FIFO is not a run file.
add_test(NAME cli.cmdline.weights_empty
         COMMAND ${gap8_expect} 2 "^gap8sim run: --weights: an empty path \\(leave --weights out for synthetic weights\\)"
                 sh -c "exec ${sim} run --weights ''")
add_test(NAME cli.cmdline.input_empty
         COMMAND ${gap8_expect} 2 "^gap8sim run: --input: an empty path \\(synthetic: the built-in input\\)"
                 sh -c "exec ${sim} run --input ''")
add_test(NAME cli.cmdline.run_file_fifo
         COMMAND ${gap8_expect} 2 "run.fifo: a FIFO \\(named pipe\\), not a regular file" sh -c
                 "rm -f ${cmdline_work}/run.fifo && mkfifo ${cmdline_work}/run.fifo && exec ${sim} run ${cmdline_work}/run.fifo --print-config")
set_tests_properties(cli.cmdline.run_file_fifo PROPERTIES TIMEOUT 20)

# The L1 budget: a run file's is named as the run file's, and --help gives the real range.
gap8_cli_expect(cli.cmdline.l1_budget_run_file EXIT 2
                MATCH "^gap8sim run: [^\n]*/run_files/l1_budget_runner.yaml:2: l1_budget_bytes: 65536 is more than the layer runner's L1 buffer, [0-9]+ bytes"
                COMMAND ${sim} run ${run_files}/l1_budget_runner.yaml)
gap8_cli_expect(cli.cmdline.l1_budget_help EXIT 0
                MATCH "to the layer runner's L1 buffer,[ \n]+38212 bytes"
                COMMAND ${sim} run --help)

# A run file holds a power experiment: supplies, the trace, power model keys.
gap8_cli_expect(cli.cmdline.run_file_supplies EXIT 0
                MATCH "fc_vdd_v: 1\\.1 [^\n]*\\[set by [^\n]*power_experiment.yaml:4\\]\n +cl_vdd_v: 1\\.0 [^\n]*\\[set by [^\n]*power_experiment.yaml:5\\].*dynamic_scale: 1\\.25 [^\n]*\\[set by [^\n]*power_experiment.yaml:10\\]"
                COMMAND ${sim} run ${run_files}/power_experiment.yaml --print-config)
gap8_cli_expect(cli.cmdline.run_file_options_win EXIT 0
                MATCH "fc_vdd_v: 0\\.9 [^\n]*\\[set by --vdd\\]\n +cl_vdd_v: 0\\.9 [^\n]*\\[set by --vdd\\]"
                COMMAND ${sim} run ${run_files}/power_experiment.yaml --vdd 0.9 --print-config)
add_test(NAME cli.cmdline.run_file_trace
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_file_trace.sh ${sim} ${run_files} ${cmdline_work}/run_file_trace)
gap8_cli_expect(cli.cmdline.run_file_sample_rate_alone EXIT 2
                MATCH "sample_rate_alone.yaml:1: trace.sample_rate is the rate of the power trace: it needs trace.dir \\(or --trace-dir DIR\\)"
                COMMAND ${sim} run ${run_files}/sample_rate_alone.yaml)
gap8_cli_expect(cli.cmdline.run_file_platform_key_at_top EXIT 2
                MATCH "misplaced_key.yaml:2: cluster: unknown key \\(a platform key: write it under platform:, as platform.cluster\\)\n$"
                COMMAND ${sim} run ${run_files}/misplaced_key.yaml)

if(GAP8_TARGET_TOOLCHAIN_FOUND)
  add_test(NAME cli.cmdline.version_in_reports
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/build_info_reports.sh ${sim} ${cmdline_work}/reports
                   $<TARGET_PROPERTY:hello,TARGET_ELF>)
  # A --regions prefix that no function begins is an error, not a region of 0 cycles.
  gap8_cli_expect(cli.cmdline.regions_no_match EXIT 2
                  MATCH "^gap8sim exec: --regions: code region \"mm\": prefix \"pulp_nn_matmul\" matches no function of the program\n$"
                  COMMAND ${sim} exec $<TARGET_PROPERTY:hello,TARGET_ELF> --regions mm=pulp_nn_matmul)
  # The HyperRAM costs host memory only where it is touched.
  add_test(NAME cli.cmdline.hyperram_rss
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hyperram_rss.sh ${sim} $<TARGET_PROPERTY:hello,TARGET_ELF>)
  set_tests_properties(cli.cmdline.hyperram_rss PROPERTIES SKIP_RETURN_CODE 77)
endif()

# An unknown command is one line too.
gap8_cli_expect(cli.cmdline.unknown_command EXIT 2
                MATCH "^gap8sim: unknown command 'rn' \\(did you mean run\\?\\); 'gap8sim --help' lists the commands\n$"
                COMMAND ${sim} rn)
