#!/bin/sh
# Runs one libFuzzer target briefly from its seeds: the files of each SEED_DIR that exists (a missing
# one, e.g. ../shared's samples, is a warning) and those SEED_WRITER writes ("-" for none).
# usage: run_fuzz.sh FUZZER SEED_WRITER WORK_DIR SECONDS SEED_DIR...
set -eu
fuzzer=$1 writer=$2 work=$3 seconds=$4
shift 4
rm -rf "$work" && mkdir -p "$work/corpus"
if [ "$writer" != "-" ]; then "$writer" "$work/corpus"; fi
for dir in "$@"; do
  if [ -d "$dir" ]; then
    find "$dir" -maxdepth 1 -type f -exec cp {} "$work/corpus/" \;
  else
    echo "WARN: seed folder $dir not found; fuzzing without it"
  fi
done
if [ -z "$(ls "$work/corpus")" ]; then
  echo "no seeds for $fuzzer" >&2
  exit 1
fi
cd "$work"
exec "$fuzzer" -max_total_time="$seconds" -runs=2000000 -max_len=4096 -rss_limit_mb=1024 -timeout=5 \
  -print_final_stats=1 corpus
