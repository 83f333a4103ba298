#!/bin/sh
# gap8sim trace compare end to end: a "measured" trace (3.7 ms later, x 1.08, noise, DI1 edge 4 dropped,
# 10 kSps tidy CSV) against a run-like simulated .rld (64 kSps, toggle convention); without DI1
# (cross-correlation, 1 kSps); a trace against its own conversion (trace synth's convention); the errors.
# Usage: trace_compare.sh GAP8SIM MAKE_COMPARE_TRACES WORKDIR
set -eu
sim=$1
make=$2
dir=$3
mkdir -p "$dir"
cd "$dir"
rm -f ./*.rld ./*.csv ./*.svg ./*.json ./*.txt
"$make" .
fail() { echo "FAIL: $1"; cat out.txt 2>/dev/null; exit 1; }

"$sim" trace compare meas.csv sim.rld -o overlay.svg > out.txt
grep -q "aligned on   DI1 edges: 10 simulated, 9 measured, 9 paired, 0 extra" out.txt || fail "edge counts"
grep -Eq "offset       3\.(6|7)[0-9]* ms" out.txt || fail "offset not ~3.7 ms"
grep -Eq "gain         1\.0(7[0-9]|8[0-9]|90)" out.txt || fail "gain not ~1.08"
grep -q "missing edge 4 at .*the end of conv3 (layer 3) and the start of conv4 (layer 4)" out.txt || fail "missing edge"
grep -q "conv3+conv4" out.txt || fail "merged row"
grep -c "missing edge" out.txt | grep -qx 1 || fail "more than one missing edge"
grep -q "<svg" overlay.svg && grep -q 'data-name="conv2"' overlay.svg || fail "overlay plot"
ls overlay.svg.*.partial >/dev/null 2>&1 && fail "an overlay temporary left"

"$sim" trace compare meas.csv sim.rld --json > out.json
for field in '"method": "di1"' '"offset_s"' '"gain"' '"missing_edges"' '"edge": 4' '"layers"' '"totals"' \
    '"name": "conv3+conv4"' '"sim_duration_s"' '"meas_duration_s"' '"duration_diff_pct"' '"sim_energy_J"' \
    '"meas_energy_J"' '"energy_diff_pct"'; do
    grep -q "$field" out.json || { cp out.json out.txt; fail "JSON lacks $field"; }
done

"$sim" trace compare meas_nodi1.rld sim.rld > out.txt
grep -q "aligned by   cross-correlation" out.txt || fail "xcorr not used"
grep -Eq "offset       3\.(6|7)[0-9]* ms" out.txt || fail "xcorr offset not ~3.7 ms"
grep -Eq "gain         1\.0(7[0-9]|8[0-9]|90)" out.txt || fail "xcorr gain not ~1.08"

# trace synth's convention (layers = DI1 high intervals), against its own tidy CSV: nothing differs.
"$sim" trace synth synth.rld --samples 4000 --rate 1000
"$sim" trace convert synth.rld synth.csv 2>/dev/null
"$sim" trace compare synth.csv synth.rld > out.txt
grep -q "DI1 edges: 6 simulated, 6 measured, 6 paired" out.txt || fail "synth edges"
grep -Eq "offset       -?0\.000000 ms" out.txt || fail "synth offset not 0"
grep -q "gain         1.0000" out.txt || fail "synth gain not 1"

# A logger CSV (the RocketLogger's CSV mode) of four frames marked by level, against the one-frame run:
# --markers level; each frame compared, means and standard deviations.
"$sim" trace compare meas_level_logger.csv sim.rld --markers level > out.txt
grep -q "markers: simulated toggle, measured level" out.txt || fail "level markers"
grep -q "frames       4 comparisons" out.txt || fail "four comparisons"
grep -Eq "gain         1\.0(7[0-9]|8[0-9]|90)" out.txt || fail "level: gain not ~1.08"
grep -q "sd ms" out.txt || fail "no sd columns"
! grep -q "missing edge\|left out" out.txt || fail "level: edges missing"
"$sim" trace info meas_level_logger.csv > out.txt
grep -q "logger-csv" out.txt || fail "info of a logger CSV"

set +e
"$sim" trace compare meas_cl.csv sim_fc.rld > out.txt 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "no common domain: exit $rc, expected 2"
grep -q "meas_cl.csv and sim_fc.rld: no domain in common: meas_cl.csv has cl (power); sim_fc.rld has fc (power)" out.txt ||
    fail "no common domain message"

set +e
"$sim" trace compare synth.csv sim.rld > out.txt 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "mismatched layers: exit $rc, expected 2"
grep -q "the layers do not match: sim.rld marks 9 layers with 10 DI1 edges, synth.csv has 6 DI1 edges" out.txt ||
    fail "mismatched layers message"
echo "trace compare ok"
