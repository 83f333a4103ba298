#!/bin/sh
# A run stopped by --max-cycles reports the frames that finished (with their layers), the set-up and offload
# times it measured (null when it stopped before them), that the network did not end, and that no trace set
# was written (the trace folder stays empty). Frames of resblock γ0.125 last about 1.53 M FC cycles at 250 MHz,
# so 20.5 M cycles end 13 of them.
# Usage: run_cut_short.sh GAP8SIM WORKDIR
set -u
sim=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
failed=0
fail() { echo "FAIL: $*"; failed=1; }
net="--network resblock --gamma 0.125 --no-bypass --frames 20"

"$sim" run $net --max-cycles 20500000 --json --trace-dir tr >cut.json 2>cut.err
rc=$?
[ "$rc" = 4 ] || fail "exit $rc, expected 4 (--max-cycles)"
grep -q '^  "end": "max_cycles",$' cut.json || fail "no end max_cycles"
grep -q '^  "network_ended": false,$' cut.json || fail "no network_ended false"
grep -q '^  "frames_requested": 20,$' cut.json || fail "no frames_requested 20"
grep -Eq '^  "setup_ps": [1-9][0-9]*,$' cut.json || fail "setup_ps is not the measured time: $(grep setup_ps cut.json)"
grep -Eq '^  "offload_ps": [1-9][0-9]*,$' cut.json || fail "offload_ps is not measured: $(grep offload_ps cut.json)"
frames=$(grep -c '^      "layers": \[$' cut.json)
[ "$frames" = 13 ] || fail "$frames frames with their layers in the JSON, expected the 13 that finished"
grep -q '"written": false,' cut.json || fail "the trace field does not say it was not written"
grep -q '"reason": "the run ended before the network did"' cut.json || fail "no reason for the missing trace"
grep -q "no trace written: the run ended before the network did (13 of 20 frames finished)" cut.err ||
  fail "stderr: $(cat cut.err)"
[ -z "$(ls tr)" ] || fail "a trace was written: $(ls tr)"

"$sim" run $net --max-cycles 7000000 >cut.txt 2>cut.err
grep -q "^the run ended (max_cycles) before the network did: 4 of 20 frames finished; their layers follow$" \
  cut.txt || fail "text: no frames line: $(head -12 cut.txt)"
grep -q "^frame 1 of 4 finished (every frame's layers are in --json)$" cut.txt || fail "text: no frame 1 of 4"
grep -Eq "^outside the inference: set-up \(boot, network set-up\) [0-9]+\.[0-9]{3} us, offload" cut.txt ||
  fail "text: no measured set-up: $(grep 'outside' cut.txt)"

# Stopped before the first offload: nothing finished and neither time is known.
"$sim" run $net --max-cycles 1000 --json >early.json 2>/dev/null
grep -q '^  "setup_ps": null,$' early.json || fail "early: setup_ps $(grep setup_ps early.json)"
grep -q '^  "offload_ps": null,$' early.json || fail "early: offload_ps $(grep offload_ps early.json)"
grep -q '^  "frames": \[\],$' early.json || fail "early: frames not empty"

[ "$failed" -eq 0 ] && echo "cut-short run reports ok"
exit "$failed"
