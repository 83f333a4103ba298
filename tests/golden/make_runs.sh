#!/usr/bin/env bash
# Writes the golden regression's run files (tests/golden/runs/*.yaml, README.md): every network of the family
# and DORY's three examples, each in its default deployment style and in the other one, at the two clock
# settings; and the family's three network files (configs/networks) at both. Run from anywhere; it replaces
# the folder's *.yaml. The baseline is then recorded from them (README.md, "Refresh").
# usage: make_runs.sh [OUT_DIR]   (default tests/golden/runs; golden.runs_complete writes them elsewhere)
set -euo pipefail
out=${1:-"$(cd "$(dirname "$0")" && pwd)/runs"}
mkdir -p "$out"
rm -f "$out"/*.yaml
clocks=("fc50-cl100 50 100" "fc250-cl175 250 175")

# write ID CLOCK_NAME FC CL WHAT BODY
write() {
  local id=$1 name=$2 fc=$3 cl=$4 what=$5 body=$6
  cat >"$out/$id.$name.yaml" <<YAML
# The golden regression (tests/golden/README.md): $what at FC $fc / cluster $cl MHz.
# Written by tests/golden/make_runs.sh; tests/golden/baseline.json holds its layers. Paths: relative to this file.
${body}clocks: {fc_mhz: $fc, cl_mhz: $cl}
YAML
}

family=()
for g in 1.0 0.5 0.25 0.125; do
  for b in bypass nobypass; do family+=("resblock $g $b"); done
done
family+=("depthwise 0.125 nobypass")

for c in "${clocks[@]}"; do
  read -r name fc cl <<<"$c"
  for f in "${family[@]}"; do
    read -r block g b <<<"$f"
    id="$block-g$g-$b"
    bypass=$([ "$b" = bypass ] && echo true || echo false)
    net="network: {block: $block, gamma: $g, bypass: $bypass}"$'\n'
    write "$id" "$name" "$fc" "$cl" "$id, synthetic image and parameters (seed 1), deployed as v3 (its default)" "$net"
    write "$id@dory-gap8" "$name" "$fc" "$cl" "$id, synthetic image and parameters (seed 1), deployed as dory-gap8" \
      "${net}deploy: dory-gap8"$'\n'
  done
  for n in resblock-g1.0-bypass resblock-g0.125-nobypass depthwise-g0.125-nobypass; do
    write "$n.netfile" "$name" "$fc" "$cl" "$n read from its network file (configs/networks), deployed as v3" \
      "model: ../../../configs/networks/$n.yaml"$'\n'
  done
  for e in "PenguiNet_32 32" "Residual_connection_test_1 32" "dscnn_test 64"; do
    read -r id bits <<<"$e"
    d="../../../data/dory-examples/$id"
    m="model: $d/model_int.onnx"$'\n'"bn_bits: $bits"$'\n'"input: $d/input.txt"$'\n'
    write "$id" "$name" "$fc" "$cl" "DORY's example $id on its input.txt, deployed as dory-gap8 (its default)" "$m"
    write "$id@v3" "$name" "$fc" "$cl" "DORY's example $id on its input.txt, deployed as v3" "${m}deploy: v3"$'\n'
  done
done
echo "wrote $(ls "$out"/*.yaml | wc -l) run files to $out"
