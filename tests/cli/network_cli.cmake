# gap8sim run on the simulated GAP8: every network of the family bit-exact against ref::infer, layer by layer
# (synthetic image and weights); PULP-Dronet v3 on the nine real frames with its DORY weights; determinism; the
# plan errors found before anything runs (exit 2).
set(sim $<TARGET_FILE:gap8sim>)
foreach(v "resblock;1.0;--bypass" "resblock;1.0;--no-bypass" "resblock;0.5;--bypass" "resblock;0.5;--no-bypass"
        "resblock;0.25;--bypass" "resblock;0.25;--no-bypass" "resblock;0.125;--bypass" "resblock;0.125;--no-bypass"
        "depthwise;0.125;--no-bypass")
  list(GET v 0 block)
  list(GET v 1 gamma)
  list(GET v 2 bypass)
  gap8_cli_expect(cli.network.bitexact.${block}-${gamma}${bypass} EXIT 0
                  MATCH "check layers: every layer's output matches ref::infer"
                  COMMAND ${sim} run --network ${block} --gamma ${gamma} ${bypass} --check layers)
endforeach()
# DORY's own tiles, and fewer cores, on the two deployed networks.
gap8_cli_expect(cli.network.bitexact.dory_tiles_v3 EXIT 0 MATCH "check layers: every layer's output matches"
                COMMAND ${sim} run --network resblock --gamma 1.0 --bypass --tiles dory --check layers)
gap8_cli_expect(cli.network.bitexact.dory_tiles_tiny_v3 EXIT 0 MATCH "check layers: every layer's output matches"
                COMMAND ${sim} run --network depthwise --gamma 0.125 --no-bypass --tiles dory --check layers)
gap8_cli_expect(cli.network.bitexact.three_cores EXIT 0 MATCH "check layers: every layer's output matches"
                COMMAND ${sim} run --network resblock --gamma 0.25 --bypass --cores 3 --check layers)
gap8_cli_expect(cli.network.bitexact.small_l1 EXIT 0 MATCH "check layers: every layer's output matches"
                COMMAND ${sim} run --network resblock --gamma 0.5 --bypass --l1-budget-bytes 12000 --check layers)
gap8_cli_expect(cli.network.frames EXIT 0 MATCH "check outputs: the two outputs match ref::infer"
                COMMAND ${sim} run --network resblock --gamma 0.125 --no-bypass --frames 3 --check outputs)

add_test(NAME cli.network.real_frames
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/real_frames.sh ${sim} ${CMAKE_SOURCE_DIR}/data)
add_test(NAME cli.network.determinism
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh ${sim} --network resblock --gamma 0.25 --bypass)

gap8_cli_expect(cli.network.l2_overflow EXIT 2
                MATCH "^gap8sim: L2 overflow at layer 0 first_conv \\(ConvBNRelu0\\): 401312 bytes are live there"
                COMMAND ${sim} run --network resblock --gamma 1.0 --bypass -p memory.l2.size_bytes=0x40000)
gap8_cli_expect(cli.network.l1_no_tile EXIT 2
                MATCH "^gap8sim: L1: layer 2 B1.conv1 \\(ConvBNRelu2\\): no tile fits the L1 budget of 3000 bytes"
                COMMAND ${sim} run --network resblock --gamma 1.0 --bypass --l1-budget-bytes 3000)
gap8_cli_expect(cli.network.l1_above_runner EXIT 2
                MATCH "^gap8sim run: --l1-budget-bytes: 40000 is more than the layer runner's L1 buffer, [0-9]+ bytes"
                COMMAND ${sim} run --network resblock --gamma 0.125 --no-bypass --l1-budget-bytes 40000)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/four_by_four.pgm "P5 4 4 255\nAAAAAAAAAAAAAAAA")
gap8_cli_expect(cli.network.pgm_wrong_size EXIT 2 MATCH "four_by_four.pgm.*4x4"
                COMMAND ${sim} run --network resblock --gamma 0.125 --input ${CMAKE_CURRENT_BINARY_DIR}/four_by_four.pgm)
foreach(sig INT TERM)
  add_test(NAME cli.network.interrupt_${sig} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_interrupt.sh ${sim} ${sig})
endforeach()
gap8_cli_expect(cli.network.l1_moved EXIT 2
                MATCH "^gap8sim: the built-in layer runner is linked for the build's memory map: cluster.tcdm"
                COMMAND ${sim} run --network resblock --gamma 0.125 -p cluster.tcdm.size_bytes=0x8000)
