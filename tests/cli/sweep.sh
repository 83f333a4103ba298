#!/bin/bash
# gap8sim sweep as a user meets it, on a small sweep of the smallest network (a few seconds):
#   resume          a second run into the same folder runs nothing and leaves the files as they were
#   failed_point    a point that cannot run is a "failed" row with its error; the others run; status 1
#   budgets         l2_budget_bytes and l1_budget_bytes as axes reach the runs
#   interrupt       SIGINT mid-sweep: status 130, every row whole; the same command again completes it, and
#                   the result equals an uninterrupted run's
#   parallel_shards four shards through GNU parallel, merged: identical to the unsharded run
#   merge_refuses   merge refuses two different sweeps, and two commits
#   errors          the sweep file's errors name the file, the line and the YAML path
#   plot            the plot is a valid SVG (rsvg-convert reads it) with the front's markers
# usage: sweep.sh GAP8SIM CASE WORK_DIR
set -u
sim=$1 case=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
cat >small.yaml <<'YAML'
network: resblock
gamma: 0.125
bypass: false
axes:
  cores: [2, 4, 8]
  opp: [energy-efficient, max-performance]
YAML

case $case in
resume)
  "$sim" sweep small.yaml -o out -j 2 || fail "first run: status $?"
  [ "$(tail -n +2 out/results.csv | wc -l)" = 6 ] || fail "not 6 rows"
  cp out/results.csv first.csv
  "$sim" sweep small.yaml -o out -j 2 2>second.txt || fail "second run: status $?"
  cat second.txt
  grep -q "0 run, 6 already done" second.txt || fail "the second run did work"
  cmp out/results.csv first.csv || fail "results.csv changed"
  echo "second run: no point run, results.csv unchanged"
  ;;
failed_point)
  cat >bad.yaml <<'YAML'
network: resblock
gamma: 0.125
bypass: false
axes:
  l1_budget_bytes: [38000, 1]
YAML
  "$sim" sweep bad.yaml -o out -j 2
  rc=$?
  [ "$rc" = 1 ] || fail "status $rc, expected 1"
  cat out/results.csv
  grep -q '^0,ok,' out/results.csv || fail "point 0 did not run"
  grep -q '^1,failed,' out/results.csv || fail "point 1 is not failed"
  grep '^1,failed,' out/results.csv | grep -q 'exit status 2: .*L1 budget of 1 bytes' || fail "point 1's error is not the run's"
  ;;
budgets)
  # The L1 and L2 budgets as axes: the run takes them from the point's run file (a budget too small for
  # the first layer fails that point, and only that one).
  cat >budgets.yaml <<'YAML'
network: resblock
gamma: 0.125
bypass: false
axes:
  l2_budget_bytes: [400000, 1000]
  l1_budget_bytes: [38000, 20000]
YAML
  "$sim" sweep budgets.yaml -o out -j 2
  rc=$?
  cat out/results.csv
  [ "$rc" = 1 ] || fail "status $rc, expected 1"
  grep -q '^0,ok,' out/results.csv && grep -q '^1,ok,' out/results.csv || fail "the points within the budgets did not run"
  grep -q '^2,failed,.*exit status 2: .*L2' out/results.csv || fail "point 2 (1000 bytes of L2) did not fail on L2"
  grep -q '^3,failed,.*exit status 2: .*L2' out/results.csv || fail "point 3 (1000 bytes of L2) did not fail on L2"
  [ "$(sed -n 2p out/results.csv | cut -d, -f16)" != "$(sed -n 3p out/results.csv | cut -d, -f16)" ] ||
    fail "the L1 budget changed no cycle count"
  grep -q 'l2_budget_bytes: 1000' out/points/0002.yaml || fail "point 2's run file has no l2_budget_bytes"
  ;;
interrupt)
  "$sim" sweep small.yaml -o clean -j 1 -q || fail "clean run: status $?"
  env --default-signal=INT "$sim" sweep small.yaml -o out -j 1 >/dev/null 2>err.txt &
  pid=$!
  n=0
  while [ "$(wc -l <out/results.jsonl 2>/dev/null || echo 0)" -lt 2 ] && [ $n -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
  kill -INT "$pid"
  wait "$pid"
  rc=$?
  cat err.txt
  [ "$rc" = 130 ] || fail "status $rc, expected 130"
  rows=$(wc -l <out/results.jsonl)
  [ "$rows" -ge 2 ] && [ "$rows" -lt 6 ] || fail "$rows rows after the interruption"
  python3 -c "import json,sys; [json.loads(l) for l in open('out/results.jsonl')]" || fail "a cut JSON line"
  [ "$(tail -n +2 out/results.csv | wc -l)" = "$rows" ] || fail "results.csv and results.jsonl differ in rows"
  "$sim" sweep small.yaml -o out -j 2 2>again.txt || fail "resumed run: status $?"
  cat again.txt
  grep -q "$((6 - rows)) run, $rows already done" again.txt || fail "the resumed run did not run only the rest"
  cmp out/results.csv clean/results.csv || fail "the completed sweep differs from the uninterrupted one"
  cmp out/results.jsonl clean/results.jsonl || fail "results.jsonl differs from the uninterrupted one"
  echo "interrupted after $rows rows, completed by a second run, identical to an uninterrupted run"
  ;;
parallel_shards)
  "$sim" sweep small.yaml -o whole -j 2 -q || fail "unsharded run: status $?"
  seq 1 4 | parallel -j 2 "$sim" sweep small.yaml -o shard-{} --shard {}/4 -j 1 -q || fail "parallel: status $?"
  for i in 1 2 3 4; do echo "shard $i: $(tail -n +2 shard-$i/results.csv | cut -d, -f1 | tr '\n' ' ')"; done
  "$sim" sweep merge shard-1 shard-2 shard-3 shard-4 -o merged || fail "merge: status $?"
  cmp merged/results.csv whole/results.csv || fail "merged results.csv differs from the unsharded run's"
  cmp merged/results.jsonl whole/results.jsonl || fail "merged results.jsonl differs"
  echo "4 shards through GNU parallel, merged: identical to the unsharded run"
  ;;
merge_refuses)
  sed 's/cores: \[2, 4, 8\]/cores: [2, 4]/' small.yaml >other.yaml
  "$sim" sweep small.yaml -o a --shard 1/4 -j 2 -q || fail "a"
  "$sim" sweep other.yaml -o b --shard 2/4 -j 2 -q || fail "b"
  out=$("$sim" sweep merge a b -o m 2>&1); rc=$?
  echo "$out"
  [ "$rc" = 2 ] && echo "$out" | grep -q "hold different sweeps" || fail "two sweeps merged (status $rc)"
  "$sim" sweep small.yaml -o c --shard 2/4 -j 2 -q || fail "c"
  sed -i 's/"commit": "[^"]*"/"commit": "0000000"/' c/sweep.json
  out=$("$sim" sweep merge a c -o m 2>&1); rc=$?
  echo "$out"
  [ "$rc" = 2 ] && echo "$out" | grep -q "different gap8sim builds" || fail "two commits merged (status $rc)"
  out=$("$sim" sweep other.yaml -o a -q 2>&1); rc=$?
  echo "$out"
  [ "$rc" = 2 ] && echo "$out" | grep -q "holds the results of sweep" || fail "another sweep ran into a's folder"
  [ ! -e m/results.csv ] || fail "a refused merge wrote results"
  ;;
errors)
  printf 'network: resblock\naxes:\n  gamma: [0.125, 0.3]\n' >e1.yaml
  printf 'network: resblock\naxes:\n  gama: [0.125]\n' >e2.yaml
  printf 'network: resblock\ncores: 4\naxes:\n  cores: [2, 8]\n' >e3.yaml
  printf 'axes:\n  cores: []\n' >e4.yaml
  printf 'axes: {cores: [2]}\npoints: [{cores: 2}]\n' >e5.yaml
  printf 'points:\n  - {gamma: 0.125}\n  - {platform.cluster.tcdm.bankz: 8}\n' >e6.yaml
  check() {
    out=$("$sim" sweep "$1" -o out 2>&1); rc=$?
    echo "$out"
    [ "$rc" = 2 ] || fail "$1: status $rc, expected 2"
    echo "$out" | grep -Eq -- "$2" || fail "$1: no match for: $2"
  }
  check e1.yaml 'e1.yaml:3: network.gamma: .*0.3'
  check e2.yaml 'e2.yaml:3: axes.gama: unknown key \(did you mean gamma\?\)'
  check e3.yaml 'e3.yaml:4: axes.cores: cores is also a fixed key \(line 2\)'
  check e4.yaml 'e4.yaml:2: axes.cores: expected a non-empty list'
  check e5.yaml 'e5.yaml:2: points: a sweep has axes: or points:, not both'
  check e6.yaml 'e6.yaml:3: platform.cluster.tcdm.bankz: unknown key'
  [ ! -e out ] || fail "a refused sweep created its folder"
  ;;
plot)
  "$sim" sweep small.yaml -o out -j 2 -q || fail "run: status $?"
  "$sim" sweep plot out -o plot.svg || fail "plot: status $?"
  rsvg-convert plot.svg -o plot.png || fail "not a valid SVG"
  front=$(grep -o 'class="front"' plot.svg | wc -l)
  dominated=$(grep -o 'class="dominated"' plot.svg | wc -l)
  echo "front markers: $front, dominated: $dominated"
  [ "$front" -ge 2 ] && [ $((front + dominated)) = 12 ] || fail "not 6 points in each of the two panels with a front"
  ;;
*) fail "unknown case $case" ;;
esac
