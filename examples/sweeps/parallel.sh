#!/bin/bash
# A sweep in N shards through GNU parallel, then merged: on this machine, or on several with --sshlogin.
#   examples/sweeps/parallel.sh SWEEP.yaml OUTDIR [N] [parallel options...]
#   examples/sweeps/parallel.sh examples/sweeps/family.yaml sweeps/family 4
#   # several hosts (each with gap8sim on its PATH and this checkout at the same path, OUTDIR shared or
#   # fetched back with --return):
#   examples/sweeps/parallel.sh examples/sweeps/family.yaml sweeps/family 8 --sshlogin 4/hostA,4/hostB --workdir .
# Each shard runs its points one at a time (-j 1): parallel spreads the shards over the job slots.
set -euo pipefail
sweep=${1:?usage: parallel.sh SWEEP.yaml OUTDIR [N] [parallel options...]}
out=${2:?usage: parallel.sh SWEEP.yaml OUTDIR [N] [parallel options...]}
n=${3:-$(nproc)}
shift $(($# < 3 ? $# : 3))
gap8sim=${GAP8SIM:-gap8sim}
seq 1 "$n" | parallel --halt never "$@" \
    "$gap8sim" sweep "$sweep" -o "$out/shard-{}" --shard "{}/$n" -j 1 -q || true
"$gap8sim" sweep merge "$out"/shard-* -o "$out/all"
