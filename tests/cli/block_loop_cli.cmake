# The block loop against the per-instruction loop (block_loop.sh): every example, the benchmarks (cut) and
# the test programs, on the default platform and on variants that reach the loop's other paths (no icache,
# a 2-way FC icache with 4-byte lines, one cluster core, code regions). Labels: blocks.
set(block_loop ${CMAKE_CURRENT_SOURCE_DIR}/block_loop.sh)
macro(block_loop_test name elf)
  add_test(NAME cli.block_loop.${name} COMMAND ${block_loop} ${sim} ${elf} ${ARGN})
  set_tests_properties(cli.block_loop.${name} PROPERTIES LABELS blocks)
endmacro()
foreach(prog hello matmul cluster_sync sync_stress dma_2d markers_toggle)
  block_loop_test(${prog} ${CMAKE_BINARY_DIR}/examples/${prog}.elf)
endforeach()
block_loop_test(int_bench $<TARGET_PROPERTY:int_bench,TARGET_ELF> --max-cycles 4000000)
block_loop_test(cluster_bench $<TARGET_PROPERTY:cluster_bench,TARGET_ELF> --max-cycles 600000)
foreach(prog crc sort recursion strings muldiv shifts_bits compressed printf_fmt exitcode illegal
        unmapped_store traps perf periph cluster_faults dma_faults hyperram code_regions rom_store
        bootaddr_store tohost_unmapped arch_sig xpulp_c)
  block_loop_test(${prog} $<TARGET_PROPERTY:${prog},TARGET_ELF>)
endforeach()
block_loop_test(spin $<TARGET_PROPERTY:spin,TARGET_ELF> --max-cycles 200000)
set(matmul ${CMAKE_BINARY_DIR}/examples/matmul.elf)
block_loop_test(matmul_no_icache ${matmul} -p fc.icache.enabled=false -p cluster.icache.enabled=false)
block_loop_test(matmul_small_lines ${matmul} -p fc.icache.line_bytes=4 -p fc.icache.ways=2
                -p cluster.icache.line_bytes=4)
block_loop_test(matmul_one_core ${matmul} -p cluster.cores=1)
block_loop_test(matmul_regions ${matmul} --regions "kernel=mm_;barrier=gap8_cl_team_barrier")
block_loop_test(int_bench_small_lines $<TARGET_PROPERTY:int_bench,TARGET_ELF> --max-cycles 2000000
                -p fc.icache.line_bytes=4 -p fc.icache.ways=1)
