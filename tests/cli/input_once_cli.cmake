# gap8sim run reads --input and the weights once, and opens them without blocking (issue 10): a pipe,
# /dev/stdin and a FIFO serve as the input; a FIFO with no writer is an error at once (run_input_once.sh).
foreach(case process_substitution dev_stdin_file dev_stdin_pipe fifo_writer fifo_no_writer weights_fifo)
  add_test(NAME cli.run.input_once.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_input_once.sh $<TARGET_FILE:gap8sim> ${CMAKE_SOURCE_DIR}/data
                   ${CMAKE_CURRENT_BINARY_DIR}/input_once/${case} ${case})
  set_tests_properties(cli.run.input_once.${case} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
