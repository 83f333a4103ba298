#!/usr/bin/env bash
# Host instructions per simulated instruction, counted by callgrind on whole processes (bench/README.md
# "Host instructions per simulated instruction"). The count does not depend on the machine's load.
#
#   bash bench/host_insns.sh [GAP8SIM] [BUILD_DIR]
#
# GAP8SIM defaults to build/sim/gap8sim, BUILD_DIR (where the target ELFs are) to build/. Prints one
# Markdown row per workload: simulated instructions (all cores), host instructions, their ratio. The FC
# row is the marginal cost: int_bench cut at two cycle limits, the difference of the host instructions over
# the difference of the simulated ones (start-up and the report cancel out).
set -euo pipefail
sim=${1:-build/sim/gap8sim}
build=${2:-build}
here=$(cd "$(dirname "$0")/.." && pwd)
command -v valgrind > /dev/null || { echo "host_insns.sh: valgrind is not installed" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# host_and_sim NAME ARGS...: runs gap8sim ARGS --json under callgrind; prints "host sim".
host_and_sim() {
    local name=$1
    shift
    local status=0
    valgrind --tool=callgrind --callgrind-out-file="$tmp/$name.out" "$sim" "$@" --json > "$tmp/$name.json" \
        2> "$tmp/$name.err" || status=$?
    # 4: --max-cycles reached, which the FC rows ask for.
    if [ "$status" != 0 ] && [ "$status" != 4 ]; then
        cat "$tmp/$name.err" >&2
        echo "host_insns.sh: gap8sim $* exited with $status" >&2
        exit 1
    fi
    local host
    host=$(callgrind_annotate "$tmp/$name.out" 2> /dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
    local sim_insns
    sim_insns=$(python3 - "$tmp/$name.json" << 'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
if "instructions" in d and isinstance(d["instructions"], int):
    print(d["instructions"])                      # run: every core's
else:
    n = d["fc"]["instructions"]                   # exec: the FC's and every cluster core's
    for c in d.get("cluster", {}).get("cores", []):
        n += c.get("instructions", 0)
    print(n)
EOF
)
    echo "$host $sim_insns"
}

row() { # row LABEL HOST SIM
    python3 -c "import sys; h, s = int(sys.argv[2]), int(sys.argv[3]); print(f'| {sys.argv[1]} | {s:,} | {h:,} | {h / s:.1f} |')" "$@"
}

echo "| workload | simulated instructions | host instructions | per simulated instruction |"
echo "|---|---|---|---|"
read -r h1 s1 < <(host_and_sim fc_short exec "$build/bench/int_bench.elf" --max-cycles 50000000)
read -r h2 s2 < <(host_and_sim fc_long exec "$build/bench/int_bench.elf" --max-cycles 150000000)
row "RV32IMC on the FC, marginal (int_bench cut at 50 M and 150 M cycles)" $((h2 - h1)) $((s2 - s1))
read -r h s < <(host_and_sim int exec "$build/bench/int_bench.elf")
row "int_bench (whole process)" "$h" "$s"
read -r h s < <(host_and_sim cluster exec "$build/bench/cluster_bench.elf")
row "cluster_bench, 8 cores (whole process)" "$h" "$s"
read -r h s < <(host_and_sim tiny run "$here/configs/runs/tiny-pulp-dronet.yaml")
row "run γ 0.125, no by-pass (whole process)" "$h" "$s"
read -r h s < <(host_and_sim baseline run --gamma 1.0 --bypass)
row "run γ 1.0, by-pass (whole process)" "$h" "$s"
