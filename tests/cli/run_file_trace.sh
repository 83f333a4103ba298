#!/bin/sh
# A run file's trace: {dir, sample_rate}: the trace set in DIR (relative to the run file's folder) at the rate.
# usage: run_file_trace.sh GAP8SIM RUN_FILES_DIR WORK_DIR
set -u
bin=$1 files=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
sed 's|^  dir: .*|  dir: traces|' "$files/power_experiment.yaml" > run.yaml
"$bin" run run.yaml --json > run.json || { echo "FAIL: exit $?" >&2; exit 1; }
fail=0
for f in power.rld power.csv power_tidy.csv power.svg report.json; do
  [ -s "traces/$f" ] || { echo "FAIL: traces/$f missing" >&2; fail=1; }
done
grep -q '"sample_rate_Sps": 1000' run.json || { echo "FAIL: not at 1000 Sps" >&2; fail=1; }
"$bin" trace info traces/power.rld | grep -q "1000 Sps" || { echo "FAIL: the .rld is not at 1000 Sps" >&2; fail=1; }
[ $fail -eq 0 ] && echo "ok: the run file's trace"
exit $fail
