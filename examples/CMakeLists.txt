# Example programs for the simulated GAP8 fabric controller.
add_target_program(NAME hello SOURCES hello/hello.c)
