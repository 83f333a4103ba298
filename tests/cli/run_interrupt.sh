#!/bin/sh
# A signal during `gap8sim run`: the simulation stops after the current instruction, the report says how far
# it got (ended: interrupted, the frames that finished, and the stop on stderr), and the status is 130.
# usage: run_interrupt.sh GAP8SIM INT|TERM
set -u
sim=$1 sig=$2
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
# Long enough to be interrupted in any build (50 inferences of the largest network); see interrupt.sh for
# env --default-signal.
env --default-signal=INT "$sim" run --network resblock --gamma 1.0 --bypass --frames 50 >"$out" 2>"$err" &
pid=$!
# The handler is installed once the network is deployed and the SoC built; 3 s covers that on a loaded
# machine under ASan, and the 50 inferences last far longer in any build.
sleep 3
kill -"$sig" "$pid"
wait "$pid"
rc=$?
fail() { echo "FAIL: $*"; echo "--- stdout"; tail -5 "$out"; echo "--- stderr"; tail -5 "$err"; exit 1; }
[ "$rc" = 130 ] || fail "exit status $rc, expected 130"
grep -q "ended: interrupted" "$out" || fail "no 'ended: interrupted' in the report"
# The frames that finished before the signal, of the 50 asked for (how many depends on the machine).
grep -Eq "^the run ended \(interrupted\) before the network did: [0-9]+ of 50 frames finished" "$out" ||
  fail "no 'N of 50 frames finished' in the report"
# 3 s in, the run is far past the first offload: the set-up time is the measured one (it was 0 before).
grep -Eq "^outside the inference: set-up \(boot, network set-up\) [0-9]+\.[0-9]{3} us, offload" "$out" &&
  ! grep -q "set-up (boot, network set-up) 0.000 us" "$out" || fail "the set-up time is not the measured one"
grep -q "^gap8sim run: interrupted after [0-9]* FC cycles" "$err" || fail "no interruption message"
echo "interrupted by SIG$sig: status 130, $(grep 'whole run' "$out")"
