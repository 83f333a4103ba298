# The examples run as tests: each checks its own results and prints PASS.
if(NOT GAP8_TARGET_TOOLCHAIN_FOUND)
  return()
endif()

foreach(ex IN ITEMS sync_stress dma_2d matmul)
  add_test(NAME example.${ex} COMMAND gap8sim exec $<TARGET_PROPERTY:${ex},TARGET_ELF>)
  set_tests_properties(example.${ex} PROPERTIES PASS_REGULAR_EXPRESSION "\nPASS\n" LABELS examples)
endforeach()

# The example overlay configuration is accepted and takes effect (150 MHz in the summary).
add_test(NAME example.hello_with_overlay_config
         COMMAND gap8sim exec $<TARGET_PROPERTY:hello,TARGET_ELF>
                 --config ${CMAKE_SOURCE_DIR}/examples/configs/fc_150mhz_4k_icache.yaml)
set_tests_properties(example.hello_with_overlay_config PROPERTIES PASS_REGULAR_EXPRESSION "at 150.0 MHz")

# The DORY network.c markers (examples/dory_markers): each checks the layer pad's edges itself.
foreach(conv IN ITEMS toggle level)
  add_test(NAME example.markers_${conv} COMMAND gap8sim exec $<TARGET_PROPERTY:markers_${conv},TARGET_ELF>)
  set_tests_properties(example.markers_${conv} PROPERTIES PASS_REGULAR_EXPRESSION "${conv} markers: .*: PASS"
                       LABELS examples)
endforeach()
