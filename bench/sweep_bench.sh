#!/bin/bash
# The sweep benchmark (bench/README.md "Sweep"): the 16-point ResBlock sweep and the 18-point family sweep
# (examples/sweeps/), each from an empty folder, with -j JOBS (default: the CPUs): wall time, the points'
# CPU time (user + system of every child), points per second, and the load of the machine before and after.
# usage: bench/sweep_bench.sh GAP8SIM [JOBS] [WORK_DIR]
set -euo pipefail
sim=${1:?usage: sweep_bench.sh GAP8SIM [JOBS] [WORK_DIR]}
jobs=${2:-$(nproc)}
work=${3:-$(mktemp -d)}
src=$(cd "$(dirname "$0")/.." && pwd)
echo "gap8sim: $("$sim" --version); $(nproc) CPUs; -j $jobs; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-10s %6s %9s %9s %9s %11s\n' sweep points wall_s cpu_s cpu/wall points/s
for name in resblock family; do
  rm -rf "$work/$name"
  start=$(date +%s.%N)
  "$sim" sweep "$src/examples/sweeps/$name.yaml" -o "$work/$name" -j "$jobs" -q 2>"$work/$name.log" || true
  end=$(date +%s.%N)
  points=$(tail -n +2 "$work/$name/results.csv" | wc -l)
  # The children's CPU as the sweep measured it (getrusage of its children), in seconds.
  cpu_s=$(grep -o "children's CPU [0-9hms ]*" "$work/$name.log" | sed "s/children's CPU //")
  python3 - "$name" "$points" "$start" "$end" "$cpu_s" <<'PY'
import sys, re
name, points, start, end, cpu = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
s = 0.0
for v, u in re.findall(r"(\d+) ([hms])", cpu):
    s += int(v) * {"h": 3600, "m": 60, "s": 1}[u]
wall = end - start
print(f"{name:<10} {points:6d} {wall:9.1f} {s:9.0f} {s / wall:9.2f} {points / wall:11.3f}")
PY
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "results: $work/resblock, $work/family"
