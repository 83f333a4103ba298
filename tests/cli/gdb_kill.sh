#!/bin/sh
# `kill` from GDB ends the simulation: gap8sim reports it (killed by GDB, end interrupted) and exits 130.
# usage: gdb_kill.sh GAP8SIM ELF WORK_DIR
set -u
sim=$1 elf=$2 work=$3
. "$(dirname "$0")/gdb_lib.sh"
need_gdb
start_sim exec "$elf"
run_gdb "$work/gdb.txt" "$elf" -ex 'break gap8_cluster_start' -ex 'continue' -ex 'kill'
wait_sim
[ "$sim_status" = 130 ] || fail "gap8sim's status $sim_status, expected 130"
expect "$err" 'killed by GDB after [0-9]+ FC cycles, FC at pc 0x[0-9a-f]+ \(gap8_cluster_start' "the kill message"
expect "$err" '^end +interrupted' "the summary's end"
echo "kill from GDB: status 130, $(grep 'killed by GDB after' "$err")"
