# gap8sim sweep, sweep merge and sweep plot on a small sweep of the smallest network (tests/cli/sweep.sh).
find_program(GNU_PARALLEL parallel REQUIRED)
foreach(case resume failed_point budgets interrupt parallel_shards merge_refuses errors plot)
  add_test(NAME cli.sweep.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:gap8sim> ${case}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep-${case})
endforeach()
set_tests_properties(cli.sweep.parallel_shards cli.sweep.interrupt PROPERTIES PROCESSORS 2)
# The Slurm job-array script on a single-node cluster the test starts (Debian's slurmd, slurmctld, munge;
# root): registered where they are installed (not in scripts/deps.sh: daemons, not a build dependency).
find_program(SLURMCTLD slurmctld PATHS /usr/sbin)
find_program(SLURMD slurmd PATHS /usr/sbin)
find_program(MUNGED munged PATHS /usr/sbin)
find_program(SBATCH sbatch)
if(SLURMCTLD AND SLURMD AND MUNGED AND SBATCH)
  add_test(NAME cli.sweep.slurm_array
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm.sh $<TARGET_FILE:gap8sim> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep-slurm)
  set_tests_properties(cli.sweep.slurm_array PROPERTIES PROCESSORS 2 RUN_SERIAL TRUE TIMEOUT 300)
endif()
