# Example programs for the simulated GAP8 fabric controller.
add_target_program(NAME hello SOURCES hello/hello.c)

# The example overlay configuration is accepted and takes effect (150 MHz in the summary).
if(TARGET gap8sim)
  add_test(NAME example.hello_with_overlay_config
           COMMAND gap8sim exec ${hello_ELF} --config ${CMAKE_CURRENT_SOURCE_DIR}/configs/fc_150mhz_4k_icache.yaml)
  set_tests_properties(example.hello_with_overlay_config PROPERTIES PASS_REGULAR_EXPRESSION "at 150.0 MHz")
endif()
