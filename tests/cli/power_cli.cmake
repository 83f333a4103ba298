# Power (issue 12): the run's traces end to end, the power options and their errors.
set(sim $<TARGET_FILE:gap8sim>)
set(g0125 --network resblock --gamma 0.125 --no-bypass)

add_test(NAME cli.power.trace_dir
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/power_trace.sh ${sim} $<TARGET_FILE:make_compare_traces>
                 ${CMAKE_CURRENT_BINARY_DIR}/power_trace)
set_tests_properties(cli.power.trace_dir PROPERTIES LABELS "cli;power")

# The table and the totals carry power at the operating point (the calibration point: 34 mW).
gap8_cli_expect(cli.power.table EXIT 0
                MATCH "energy_uJ.*  all layers .*  power: FC/SoC [0-9.]+ mW \\+ cluster [0-9.]+ mW = 3[34]\\.[0-9]+ mW average; energy [0-9.]+ uJ per inference"
                COMMAND ${sim} run ${g0125} --opp energy-efficient)
gap8_cli_expect(cli.power.json EXIT 0
                MATCH "\"power\": \\{\n +\"fc_energy_J\".*\"cl_leakage_mW\""
                COMMAND ${sim} run ${g0125} --json)
# -p power.KEY and --power FILE change the model; a bad key or value is an error naming it.
gap8_cli_expect(cli.power.param EXIT 0 MATCH "power: FC/SoC [0-9.]+ mW \\+ cluster 0\\.[0-9]+ mW"
                COMMAND ${sim} run ${g0125} -p power.calibration.dynamic_scale=0.001)
gap8_cli_expect(cli.power.param_range EXIT 2 MATCH "power\\.soc\\.l2\\.read_pJ"
                COMMAND ${sim} run ${g0125} -p power.soc.l2.read_pJ=-1)
gap8_cli_expect(cli.power.param_unknown EXIT 2 MATCH "power\\.soc\\.l2\\.reed_pJ: unknown key"
                COMMAND ${sim} run ${g0125} -p power.soc.l2.reed_pJ=1)
gap8_cli_expect(cli.power.file_missing EXIT 2 MATCH "nope\\.yaml: cannot open"
                COMMAND ${sim} run ${g0125} --power nope.yaml)
gap8_cli_expect(cli.power.print_config EXIT 0 MATCH "clocks:.*power:.*dynamic_scale: 2\\.2965"
                COMMAND ${sim} run ${g0125} --print-config)
gap8_cli_expect(cli.power.exec_refuses_power_keys EXIT 2 MATCH "unknown key"
                COMMAND ${sim} print-config -p power.soc.l2.read_pJ=1)
# --sample-rate takes the logger's rates only; --trace-dir must be a folder that can be made.
gap8_cli_expect(cli.power.bad_rate EXIT 2 MATCH "--sample-rate: 12345 is not a RocketLogger rate \\(1, 10, 100, 1000"
                COMMAND ${sim} run ${g0125} --trace-dir td --sample-rate 12345)
gap8_cli_expect(cli.power.bad_dir EXIT 2 MATCH "--trace-dir /proc/gap8sim/x: cannot create the folder"
                COMMAND ${sim} run ${g0125} --trace-dir /proc/gap8sim/x)
gap8_cli_expect(cli.power.rate_1k EXIT 0 MATCH "trace: [0-9]+ samples at 1000 Sps in td1k/"
                COMMAND ${sim} run ${g0125} --trace-dir td1k --sample-rate 1000)
gap8_cli_expect(cli.power.rate_without_dir EXIT 2 MATCH "--sample-rate is the rate of the power trace: it needs --trace-dir DIR"
                COMMAND ${sim} run ${g0125} --sample-rate 1000)
# Power keys each in range that add up to 3e14 mW (leakage x 10^14 from 0.5 V to 1.2 V at 0.05 V per decade):
# a warning before the run.
gap8_cli_expect(cli.power.keys_add_up_warning EXIT 4
                MATCH "gap8sim: warning: the power keys add up to 3.18e\\+14 mW at FC 250 MHz 1.20 V"
                COMMAND ${sim} run --network resblock --gamma 0.125 --no-bypass --max-cycles 1000
                        -p power.reference_vdd_v=0.5 -p power.leakage.volts_per_decade=0.05)
