#!/bin/sh
# gap8sim regress check --tolerance: the tiny network's layer 0 recorded 1 % and 4 % below what it takes (the
# baseline edited): exact by default, both fail; with cluster_cycles=2 the 1 % move passes and the 4 % one
# fails, naming the run and the layer. (And two records of one run are the same file, byte for byte.)
# usage: regress_tolerance.sh GAP8SIM WORK_DIR
set -u
sim=$1 work=$2
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
printf 'network: {block: resblock, gamma: 0.125, bypass: false}\n' > "$work/tiny.yaml"
"$sim" regress record "$work/tiny.yaml" -o "$work/b.json" || fail "record"
"$sim" regress record "$work/tiny.yaml" -o "$work/again.json" 2>/dev/null || fail "record again"
cmp "$work/b.json" "$work/again.json" || fail "two records of the same run differ"
# The first layer's cluster_cycles c becomes floor(c / (1 + p / 100)): the run is then p % above it.
scaled() {
  awk -v p="$1" '!done && /"cluster_cycles":/ { v = $2 + 0; sub(/[0-9]+/, int(v / (1 + p / 100))); done = 1 } { print }' \
    "$work/b.json" > "$work/b$1.json"
  cmp -s "$work/b.json" "$work/b$1.json" && fail "b$1.json is unchanged"
}
scaled 1
scaled 4
out=$("$sim" regress check "$work/b1.json" 2>&1); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "+1 % with the exact default: exit $rc, expected 1"
echo "$out" | grep -Eq "^  tiny 00_ConvBNRelu0: cluster_cycles [0-9]+ -> [0-9]+ \(\+[0-9]+, \+1(\.[0-9]+)? %; tolerance 0 %\)" ||
  fail "the +1 % diff line"
out=$("$sim" regress check "$work/b1.json" --tolerance cluster_cycles=2 2>&1); rc=$?
echo "$out"
[ $rc -eq 0 ] || fail "+1 % within 2 %: exit $rc, expected 0"
echo "$out" | grep -q "(1 value moved within the tolerance)" || fail "the move within the tolerance is not counted"
out=$("$sim" regress check "$work/b4.json" --tolerance cluster_cycles=2 2>&1); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "+4 % beyond 2 %: exit $rc, expected 1"
echo "$out" | grep -Eq "^  tiny 00_ConvBNRelu0: cluster_cycles .*\+4(\.[0-9]+)? %; tolerance 2 %\)" || fail "the +4 % diff line"
echo "ok"
