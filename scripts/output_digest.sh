#!/usr/bin/env bash
# Writes every simulated result a change must not move into one folder, so that two builds can be
# compared byte for byte (`diff -r A B`): bench/README.md "Every simulated result unchanged".
#
#   bash scripts/output_digest.sh OUT_DIR [GAP8SIM] [BUILD_DIR]
#
# For every target ELF (build/examples, build/bench, build/tests/programs): `exec --json` and an instruction
# trace of its first 2 M FC cycles (`--trace insn`); matmul also with `--regions`; for every run file of
# configs/runs and the 18 points of the family sweep (configs/networks x the two presets): `run --json`; the
# tiny network's and DORY's residual test's power trace sets (`--trace-dir`). The build's commit is the only
# field that differs between two builds by construction: it is replaced by "-" in every file.
set -uo pipefail
out=${1:?usage: output_digest.sh OUT_DIR [GAP8SIM] [BUILD_DIR]}
sim=${2:-build/sim/gap8sim}
build=${3:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
commit=$("$sim" --version | sed -n 's/.*commit \([0-9a-f]*\).*/\1/p')

# scrub FILE: the build's commit replaced by "-".
scrub() { [ -n "$commit" ] && sed -i "s/$commit/-/g" "$1"; }

# sim_to NAME ARGS...: gap8sim ARGS with stdout to NAME.out and the exit status appended.
sim_to() {
    local name=$1
    shift
    "$sim" "$@" > "$out/$name.out" 2> /dev/null
    echo "exit $?" >> "$out/$name.out"
    scrub "$out/$name.out"
}

for elf in "$build"/examples/*.elf "$build"/bench/*.elf "$build"/tests/programs/*.elf; do
    case $elf in *.qemu.elf) continue ;; esac
    name=$(basename "$(dirname "$elf")")-$(basename "$elf" .elf)
    sim_to "$name.exec" exec "$elf" --json --max-cycles 400000000
    "$sim" exec "$elf" --max-cycles 300000 --trace "insn:$out/$name.trace" > /dev/null 2>&1
done
sim_to examples-matmul.regions exec "$build/examples/matmul.elf" --json \
    --regions 'kernel=mm_;barrier=gap8_cl_team_barrier'
for f in "$root"/configs/runs/*.yaml; do
    sim_to "run-$(basename "$f" .yaml)" run "$f" --json
done
for f in "$root"/configs/networks/*.yaml; do
    [ "$(basename "$f")" = README.md ] && continue
    for opp in energy-efficient max-performance; do
        sim_to "family-$(basename "$f" .yaml)-$opp" run --model "$f" --opp "$opp" --json
    done
done
for f in tiny-pulp-dronet dory-residual; do
    rm -rf "$out/traces-$f"
    "$sim" run "$root/configs/runs/$f.yaml" --trace-dir "$out/traces-$f" > /dev/null 2>&1
    for t in "$out/traces-$f"/*; do scrub "$t"; done
done
echo "output_digest.sh: $(find "$out" -type f | wc -l) files in $out"
