#!/bin/bash
# A sweep as a Slurm job array: task I of N runs shard I/N into its own folder; a last job merges them.
#   sbatch --array=1-4 examples/sweeps/slurm-array.sh examples/sweeps/family.yaml sweeps/family
#   # when the array is done (or: sbatch --dependency=afterok:JOBID ...):
#   gap8sim sweep merge sweeps/family/shard-* -o sweeps/family/all
# Each task uses the CPUs Slurm gives it (--cpus-per-task, default 1); the shards are disjoint and stable, so
# a task that failed or was preempted is resubmitted alone (sbatch --array=3 ...) and resumes its folder.
#SBATCH --job-name=gap8sim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=gap8sim-sweep-%A_%a.out
set -euo pipefail
sweep=${1:?usage: sbatch --array=1-N slurm-array.sh SWEEP.yaml OUTDIR}
out=${2:?usage: sbatch --array=1-N slurm-array.sh SWEEP.yaml OUTDIR}
gap8sim=${GAP8SIM:-gap8sim}
: "${SLURM_ARRAY_TASK_ID:?run it with sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:-${SLURM_ARRAY_TASK_MAX}}
exec "$gap8sim" sweep "$sweep" -o "$out/shard-$SLURM_ARRAY_TASK_ID" --shard "$SLURM_ARRAY_TASK_ID/$count" \
    -j "${SLURM_CPUS_PER_TASK:-1}"
