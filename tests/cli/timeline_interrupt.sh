#!/bin/sh
# A signal during `exec --profile --vcd --timeline`: gap8sim exits 130 and every file is whole (the VCD ends
# on its end time, the timeline closes its array, the profile has its header) with no temporary left.
# usage: timeline_interrupt.sh GAP8SIM SPIN_ELF WORK_DIR
set -u
sim=$1 elf=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
env --default-signal=INT "$sim" exec "$elf" --profile s.tsv --vcd s.vcd --timeline s.json >out.txt 2>err.txt &
pid=$!
# Signal once the run has begun (the VCD's temporary has grown past its header); at most 30 s.
n=0
grown() { [ -n "$(find . -name 's.vcd.*.partial' -size +8k)" ]; }
while ! grown && [ $n -lt 300 ]; do sleep 0.1; n=$((n + 1)); done
kill -INT "$pid"
wait "$pid"
rc=$?
fail() { echo "FAIL: $*"; echo "--- stderr"; tail -20 err.txt; exit 1; }
[ "$rc" = 130 ] || fail "exit status $rc, expected 130"
[ -z "$(ls ./*.partial 2>/dev/null)" ] || fail "a temporary left behind: $(ls ./*.partial)"
for f in s.tsv s.tsv.folded s.vcd s.json; do [ -s "$f" ] || fail "no $f"; done
tail -n 1 s.vcd | grep -q '^#[0-9][0-9]*$' || fail "the VCD does not end on a time"
grep -q '^\$enddefinitions \$end$' s.vcd || fail "the VCD has no \$enddefinitions"
[ "$(tail -n 1 s.json)" = ']}' ] || fail "the timeline's array is not closed"
head -n 1 s.tsv | grep -q '^scope	core	kind	name	cycles	instructions	running' || fail "the profile has no header"
grep -q '^all	fc	function	main	' s.tsv || fail "the profile has no row for main"
grep -q '^fc;_start;main [0-9][0-9]*$' s.tsv.folded || fail "no folded stack fc;_start;main"
echo "interrupted: status 130, profile, VCD and timeline whole"
