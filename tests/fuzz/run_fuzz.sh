#!/bin/sh
# Runs the RLD reader fuzz target briefly: seeds = synthetic files + the RocketLogger samples if present.
# usage: run_fuzz.sh FUZZER SEED_WRITER WORK_DIR SAMPLES_DIR SECONDS
set -eu
fuzzer=$1 seeds=$2 work=$3 samples=$4 seconds=$5
rm -rf "$work" && mkdir -p "$work/corpus"
"$seeds" "$work/corpus"
if [ -d "$samples" ]; then
  cp "$samples"/*.rld "$work/corpus/"
else
  echo "WARN: $samples not found; fuzzing from the synthetic seeds only"
fi
cd "$work"
exec "$fuzzer" -max_total_time="$seconds" -runs=2000000 -max_len=4096 -rss_limit_mb=1024 -timeout=5 \
  -print_final_stats=1 corpus
