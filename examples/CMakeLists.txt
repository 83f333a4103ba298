# Example programs for the simulated GAP8 fabric controller.
add_target_program(NAME hello SOURCES hello/hello.c)

# Cluster examples: each checks its own results and prints PASS (exit code 0).
add_target_program(NAME sync_stress SOURCES cluster_sync/sync_stress.c)
add_target_program(NAME dma_2d SOURCES dma_2d/dma_2d.c)
add_target_program(NAME matmul SOURCES matmul/matmul.c matmul/matmul_kernel.S)
# Their tests are in tests/examples (CTest is enabled after this folder).

# The layer and frame markers for a DORY network.c (examples/dory_markers/dory_markers.h, traces/README.md
# "Markers from a DORY network.c"), in both conventions.
add_target_program(NAME markers_toggle SOURCES dory_markers/markers_demo.c CFLAGS -DGAP8SIM)
add_target_program(NAME markers_level SOURCES dory_markers/markers_demo.c CFLAGS -DGAP8SIM -DMARKERS_LEVEL
                   -DMARKER_LOW_LOOPS=100)
