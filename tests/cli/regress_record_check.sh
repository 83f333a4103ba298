#!/bin/sh
# gap8sim regress on two runs, the tiny network and DORY's residual test, written as a user writes them (the
# baseline in another folder than the run files, the check run from another directory): record, then check
# passes; -p cluster.tcdm.banks=8 moves the cycles: exit 1, each moved layer named with its run; --junit writes
# well-formed XML (xmllint) with a testcase per layer and the failures counted as the text counts them.
# usage: regress_record_check.sh GAP8SIM SOURCE_DIR WORK_DIR
set -u
sim=$1 src=$2 work=$3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/runs" "$work/baselines" || exit 1
printf 'network: {block: resblock, gamma: 0.125, bypass: false}\n' > "$work/runs/tiny.yaml"
d="$src/data/dory-examples/Residual_connection_test_1"
printf 'model: %s/model_int.onnx\nbn_bits: 32\ninput: %s/input.txt\n' "$d" "$d" > "$work/runs/residual.yaml"

out=$(cd "$work/runs" && "$sim" regress record tiny.yaml residual.yaml -o ../baselines/b.json 2>&1); rc=$?
echo "$out"
[ $rc -eq 0 ] || fail "record: exit $rc"
echo "$out" | grep -Eq "^wrote \.\./baselines/b\.json: 2 runs, [0-9]+ layers, 5 metrics" || fail "record's summary"
grep -q '"run_file": "../runs/tiny.yaml"' "$work/baselines/b.json" || fail "the run file is not relative to the baseline"
grep -q '"key": "model"' "$work/baselines/b.json" || fail "the model's hash is not kept"

out=$(cd / && "$sim" regress check "$work/baselines/b.json" 2>&1); rc=$?
echo "$out"
[ $rc -eq 0 ] || fail "check on the same build: exit $rc"
echo "$out" | grep -Eq "^PASS: 2 runs, [0-9]+ layers, [0-9]+ values compared" || fail "check's PASS line"

out=$("$sim" regress check "$work/baselines/b.json" -p cluster.tcdm.banks=8 --junit "$work/report.xml" 2>&1); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "check with 8 banks: exit $rc, expected 1"
echo "$out" | grep -q "with -p cluster.tcdm.banks=8" || fail "the header does not name the override"
echo "$out" | grep -Eq "^  tiny 00_ConvBNRelu0: cluster_cycles [0-9]+ -> [0-9]+ \(\+[0-9]+" || fail "tiny's layer 0 not named"
echo "$out" | grep -Eq "^  residual [0-9]+_[A-Za-z]+[0-9]+: cluster_cycles" || fail "the residual run's layers not named"
echo "$out" | grep -Eq "^FAIL: 2 of 2 runs \(tiny, residual\)" || fail "the FAIL line"

xmllint --noout "$work/report.xml" || fail "the JUnit XML is not well-formed"
layers=$(grep -c '"layer":' "$work/baselines/b.json")
tests=$(xmllint --xpath 'string(/testsuites/@tests)' "$work/report.xml")
cases=$(xmllint --xpath 'count(//testcase)' "$work/report.xml")
failures=$(xmllint --xpath 'string(/testsuites/@failures)' "$work/report.xml")
failed=$(xmllint --xpath 'count(//testcase[failure])' "$work/report.xml")
moved=$(echo "$out" | grep -E "^  (tiny|residual) " | awk '{print $1, $2}' | sort -u | wc -l)
suites=$(xmllint --xpath 'count(/testsuites/testsuite)' "$work/report.xml")
echo "junit: $suites suites, $tests tests ($cases testcases), $failures failures ($failed); baseline $layers layers, diff $moved layers"
[ "$suites" = 2 ] || fail "$suites testsuites, expected 2"
[ "$tests" = "$layers" ] && [ "$cases" = "$layers" ] || fail "tests $tests, testcases $cases, layers $layers"
[ "$failures" = "$failed" ] && [ "$failures" = "$moved" ] || fail "failures $failures, failed testcases $failed, diff layers $moved"
xmllint --xpath 'string(//testsuite[@name="tiny"]/testcase[@name="00_ConvBNRelu0"]/failure)' "$work/report.xml" |
  grep -q "tiny 00_ConvBNRelu0: cluster_cycles" || fail "the failure's text is not the diff"
echo "ok"
