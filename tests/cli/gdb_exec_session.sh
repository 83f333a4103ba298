#!/bin/sh
# gap8sim exec --gdb with Debian's gdb-multiarch on the matmul example: a breakpoint on the FC, a watchpoint
# on an L1 variable (written by cluster core 0), breakpoints hit on two cluster cores, registers and memory,
# a step, and the continue to the exit with the program's exit code; then the run's exit code and cycles
# must be those of the same run without GDB (a stop changes nothing in the simulation).
# usage: gdb_exec_session.sh GAP8SIM MATMUL_ELF WORK_DIR
set -u
sim=$1 elf=$2 work=$3
. "$(dirname "$0")/gdb_lib.sh"
need_gdb

"$sim" exec "$elf" --json >plain.json 2>plain_err.txt || fail "the plain run failed"

start_sim exec "$elf" --json
run_gdb "$work/gdb.txt" "$elf" \
    -ex 'info threads' \
    -ex 'break gap8_cluster_start' -ex 'continue' \
    -ex 'info registers pc sp a0 mstatus mhartid' \
    -ex 'x/4xw &A' \
    -ex 'delete' -ex 'watch l1_next' -ex 'continue' \
    -ex 'info threads' \
    -ex 'delete' -ex 'break compute' -ex 'continue' \
    -ex 'printf "first compute: thread %d\n", $_thread' \
    -ex 'delete' -ex 'break compute if $_thread != 2' -ex 'continue' \
    -ex 'printf "second compute: thread %d\n", $_thread' \
    -ex 'info registers mhartid lpcount0 pccr0' \
    -ex 'p/x $pc' -ex 'stepi' -ex 'p/x $pc' -ex 'x/i $pc' \
    -ex 'delete' -ex 'continue'
wait_sim
g=$work/gdb.txt
expect "$g" 'Thread 1 \(fc: running, cycle 0\)' "thread 1 is the FC, at cycle 0 before the first instruction"
expect "$g" 'Thread 9 \(cl7: powered down' "cluster core 7 is thread 9, reported powered down"
expect "$g" 'Thread 1 hit Breakpoint 1, .*gap8_cluster_start' "the FC's breakpoint"
expect "$g" '^mhartid +0x400' "the FC's mhartid (cluster 32, core 0)"
expect "$g" '^mstatus +0x1800' "mstatus: machine mode"
expect "$g" '^0x1c[0-9a-f]+ <A>:[[:space:]]+0x[0-9a-f]{8}' "L2 memory read through GDB"
expect "$g" 'Thread 2 hit Hardware watchpoint 2: l1_next' "the watchpoint on L1's l1_next, hit by cluster core 0"
expect "$g" 'New value = 26843' "the value written to l1_next (an L1 address)"
expect "$g" 'asleep' "a sleeping core is reported as such"
expect "$g" 'first compute: thread [2-9]' "a cluster core's breakpoint"
first=$(sed -n 's/^first compute: thread //p' "$g")
second=$(sed -n 's/^second compute: thread //p' "$g")
[ -n "$second" ] && [ "$first" != "$second" ] || fail "the second hit of compute is on another core ($first, $second)"
expect "$g" '^mhartid +0x[1-7][[:space:]]' "a cluster core's mhartid (cluster 0, core 1..7)"
pcs=$(grep -E '^\$[0-9]+ = 0x1c' "$g" | sed 's/.* = //')
[ "$(echo "$pcs" | wc -l)" = 2 ] || fail "two pc values around the step ($pcs)"
before=$(echo "$pcs" | head -1) after=$(echo "$pcs" | tail -1)
d=$((after - before))
[ "$d" = 2 ] || [ "$d" = 4 ] || fail "stepi moved the pc by $d bytes ($before -> $after)"
expect "$g" 'exited normally' "the continue to the exit"
[ "$sim_status" = 0 ] || fail "gap8sim's status $sim_status"

# The same simulation: exit code, end, simulated time and every core's cycles and instructions.
summary() { sed -n 's/.*"\(end\|exit_code\|time_ps\|cycles\|instructions\)": *\([^,]*\),*$/\1 \2/p' "$1"; }
summary plain.json >plain_summary.txt
summary "$out" >gdb_summary.txt
[ -s plain_summary.txt ] || fail "no summary in the plain run's JSON"
cmp -s plain_summary.txt gdb_summary.txt || { diff plain_summary.txt gdb_summary.txt; fail "the run under GDB differs from the plain run"; }
echo "exec --gdb: FC and cluster breakpoints (threads $first, $second), watchpoint, step $before -> $after, exit 0; $(wc -l <plain_summary.txt) summary values equal to the plain run's"
