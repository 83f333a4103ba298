#!/bin/sh
# Runs a libFuzzer target once on every input of a regressions folder (crashes found before, kept as
# tests); an absent or empty folder passes.
# usage: replay_regressions.sh FUZZER DIR
set -eu
fuzzer=$1 dir=$2
if [ ! -d "$dir" ] || [ -z "$(ls "$dir")" ]; then
  echo "no regression inputs in $dir"
  exit 0
fi
exec "$fuzzer" -runs=1 -rss_limit_mb=1024 -timeout=10 "$dir"/*
