#!/bin/sh
# The block loop (sim/core/block_loop.cpp) and the per-instruction loop give the same run: the whole
# `exec --json` summary (cycles, stalls by cause, the instruction mix, memory counters, icache, every
# cluster core), byte for byte. The per-instruction loop is the one an instruction tracer runs under, so
# `--trace insn:/dev/null` selects it.
# usage: block_loop.sh GAP8SIM PROG.elf [EXEC OPTIONS...]
sim=$1
elf=$2
shift 2
tmp=${TMPDIR:-/tmp}/gap8sim_block_loop.$$
trap 'rm -f "$tmp".a "$tmp".b' EXIT
"$sim" exec "$elf" "$@" --json > "$tmp.a"
a=$?
"$sim" exec "$elf" "$@" --json --trace insn:/dev/null > "$tmp.b"
b=$?
if [ "$a" != "$b" ]; then
  echo "FAIL: exit status $a (blocks) vs $b (per instruction)"
  exit 1
fi
if ! cmp -s "$tmp.a" "$tmp.b"; then
  echo "FAIL: the block loop and the per-instruction loop differ"
  diff "$tmp.a" "$tmp.b" | head -20
  exit 1
fi
instructions=$(grep -m1 '"instructions"' "$tmp.a" | tr -dc 0-9)
echo "identical: $(wc -c < "$tmp.a") bytes of --json, exit status $a, $instructions FC instructions"
