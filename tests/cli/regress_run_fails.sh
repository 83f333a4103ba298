#!/bin/sh
# A run that fails now is a failure of the check, not a pass: dscnn_test recorded with its expected outputs
# (a copy), then one value of the copy's layer 3 altered (the expected folder is not hashed): check exits 1,
# the run's line says why (check expected: MISMATCH in layer 3), and the JUnit XML counts it as an error.
# usage: regress_run_fails.sh GAP8SIM DORY_EXAMPLES_DIR WORK_DIR
set -u
sim=$1 dory=$2 work=$3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/expected" || exit 1
cp "$dory"/dscnn_test/out_layer*.txt "$work/expected/" || exit 1
d="$dory/dscnn_test"
printf 'model: %s/model_int.onnx\nbn_bits: 64\ninput: %s/input.txt\nexpected: expected\n' "$d" "$d" > "$work/dscnn.yaml"
"$sim" regress record "$work/dscnn.yaml" -o "$work/b.json" || fail "record"
# Line 1 is the header; value 100 (CHW order in this file) is on line 101: 0 becomes 77.
awk 'NR == 101 { sub(/^[0-9.]+/, "77") } { print }' "$d/out_layer3.txt" > "$work/expected/out_layer3.txt"
out=$("$sim" regress check "$work/b.json" --junit "$work/report.xml" 2>&1); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "exit $rc, expected 1"
echo "$out" | grep -Eq "^FAIL  dscnn  the run failed: check expected: MISMATCH in layer 3 .* gives 77" || fail "the run's line"
echo "$out" | grep -Eq "^FAIL: 1 of 1 run \(dscnn\): 1 run failed to run, 0 of 0 layers" || fail "the FAIL line"
xmllint --noout "$work/report.xml" || fail "the JUnit XML is not well-formed"
[ "$(xmllint --xpath 'string(/testsuites/@errors)' "$work/report.xml")" = 1 ] || fail "JUnit errors is not 1"
[ "$(xmllint --xpath 'count(//testcase[@name="run"]/error)' "$work/report.xml")" = 1 ] || fail "no error testcase"
echo "ok"
