#!/bin/sh
# A run's trace against itself at 1 kSps and 16 kSps (the default run at the max-performance point: boot and
# offload inside the first sample, five layers shorter than a 1 kSps sample): the run warns with the layers and
# the rate that resolves them; compare matches every layer it reports (+0.00), names the rest and drops none;
# info, the tidy CSV and the logger CSV label the layers as the .rld does; a RocketLogger sample file against
# the run warns that they are unrelated.
# Usage: trace_markers.sh GAP8SIM WORKDIR DATA_DIR
set -eu
sim=$1
dir=$2
data=$3
mkdir -p "$dir"
cd "$dir"
rm -rf mp1000 mp16000 ./*.txt
fail() { echo "FAIL: $1"; cat out.txt 2>/dev/null; exit 1; }

for rate in 1000 16000; do
    "$sim" run --opp max-performance --trace-dir mp$rate --sample-rate $rate > /dev/null 2> run$rate.txt
    "$sim" trace compare mp$rate/power.rld mp$rate/power.rld > out.txt
    grep -q "first_conv " out.txt || fail "$rate Sps: first_conv is not compared"
    ! grep -q "left out\|missing edge" out.txt || fail "$rate Sps: a layer left out or an edge missing"
    # Every row: time and energy +0.00.
    rows=$(sed -n '/^  layer  /,$p' out.txt | tail -n +2)
    echo "$rows" | awk '$4 != "+0.00" || $7 != "+0.00" {bad = 1} END {exit bad}' || fail "$rate Sps: a row differs"
done
cp run1000.txt out.txt
grep -q "warning: at 1000 Sps .* the layer pad cannot mark B1.add (layer 5, " out.txt || fail "no run warning"
grep -q "fc (layer 14, " out.txt || fail "warning: fc not named"
grep -q -- "--sample-rate 16000 .* resolves every one" out.txt || fail "warning: no resolving rate"
test ! -s run16000.txt || grep -qv "cannot mark" run16000.txt || { cp run16000.txt out.txt; fail "16 kSps warns"; }

"$sim" trace compare mp1000/power.rld mp1000/power.rld > out.txt
for layer in B1.add B2.bypass B2.add B3.add fc; do
    grep -q "note         $layer (layer [0-9]*) cannot be resolved, so it is not reported" out.txt ||
        fail "$layer not named as unresolved"
    ! grep -q "^  $layer " out.txt || fail "$layer reported"
done
grep -q "^  B1.bypass+B1.add+B2.conv1 " out.txt || fail "no merged row across the hidden boundary"
"$sim" trace compare mp1000/power.rld mp1000/power.rld --json > out.json
grep -q '"unresolved_layers"' out.json || { cp out.json out.txt; fail "JSON: unresolved_layers"; }

# The same layer names on every sample, whichever file is read.
"$sim" trace info mp1000/power.rld | grep "^  layer " | grep -v " + 0 s" | cut -c1-40 > rld.txt
"$sim" trace info mp1000/power_tidy.csv | grep "^  layer " | cut -c1-40 > tidy.txt
"$sim" trace info mp1000/power.csv | grep "^  layer " | grep -v " + 0 s" | cut -c1-40 > csv.txt
cmp -s rld.txt tidy.txt || { diff rld.txt tidy.txt > out.txt; fail "tidy CSV labels differ"; }
cmp -s rld.txt csv.txt || { diff rld.txt csv.txt > out.txt; fail "logger CSV labels differ"; }
"$sim" trace info mp1000/power.csv > out.txt
grep -q "mp1000/power.csv: logger-csv, file version 4" out.txt || fail "logger CSV not read"
grep -q "layer first_conv samples 0\.\." out.txt || fail "logger CSV: first_conv"
grep -Eq "layer first_conv .* uJ \(fc [0-9.]+, cl [0-9.]+\)  [0-9.]+ mW" out.txt || fail "per-layer energy"

# The same run at 1 kSps against 16 kSps: offset within a 1 kSps sample, gain near 1 (a run's levels are at
# each window's end).
"$sim" trace compare mp1000/power.rld mp16000/power.rld > out.txt
grep -Eq "offset       -?0\.[0-9]+ ms" out.txt || fail "1 kSps vs 16 kSps: offset beyond a sample"
grep -Eq "gain         (0\.9[5-9]|1\.0[0-4])" out.txt || fail "1 kSps vs 16 kSps: gain not near 1"

# A RocketLogger sample file is no measurement of this run: warned, three ways.
"$sim" trace compare "$data/rocketlogger-samples/test_full.rld" mp16000/power.rld > out.txt 2>&1
grep -q "warning: gain .* differ by more than a factor of 2" out.txt || fail "no gain warning"
grep -q "warning: supply of fc (V1): -5.93 V" out.txt || fail "no supply warning"
grep -q "warning: cross-correlation .* no common structure" out.txt || fail "no structure warning"

set +e
"$sim" trace compare mp1000/power.rld mp1000/power.rld --markers edges > out.txt 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "--markers edges: exit $rc, expected 2"
grep -q "toggle or level" out.txt || fail "--markers message"
echo "trace markers ok"
