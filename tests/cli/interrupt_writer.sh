#!/bin/sh
# A signal while a command other than exec writes a file: it exits 130 and leaves neither the file nor
# its temporary (big.csv.XXXXXX.partial) (trace synth of 10^6 samples takes seconds: long enough to be interrupted).
# usage: interrupt_writer.sh GAP8SIM WORK_DIR
set -u
sim=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
# env --default-signal: a shell starts background jobs with SIGINT ignored, and gap8sim keeps an
# ignored signal ignored; the test wants the foreground behaviour (Ctrl-C).
env --default-signal=INT "$sim" trace synth big.csv --samples 1000000 2>err.txt &
pid=$!
i=0
partial() { ls big.csv.*.partial >/dev/null 2>&1; }
while ! partial && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
partial || { echo "FAIL: no big.csv.XXXXXX.partial after 10 s"; kill "$pid"; exit 1; }
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" = 130 ] || { echo "FAIL: exit status $rc, expected 130"; cat err.txt; exit 1; }
! partial || { echo "FAIL: a big.csv.XXXXXX.partial left behind"; exit 1; }
[ ! -e big.csv ] || { echo "FAIL: a big.csv claims to be whole"; exit 1; }
echo "trace synth interrupted: status 130, no big.csv, no temporary"
