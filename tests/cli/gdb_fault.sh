#!/bin/sh
# A fault under GDB: the core stops once more on it (SIGILL at the illegal instruction, its pc readable),
# and the next continue ends the program with that signal; gap8sim's status is 3, as without --gdb.
# usage: gdb_fault.sh GAP8SIM ILLEGAL_ELF WORK_DIR
set -u
sim=$1 elf=$2 work=$3
. "$(dirname "$0")/gdb_lib.sh"
need_gdb
start_sim exec "$elf"
run_gdb "$work/gdb.txt" "$elf" -ex 'continue' -ex 'x/i $pc' -ex 'continue'
wait_sim
expect "$work/gdb.txt" 'Thread 1 received signal SIGILL, Illegal instruction' "the stop on the fault"
expect "$work/gdb.txt" '^=> 0x1c[0-9a-f]+ <main\+[0-9]+>:[[:space:]]+unimp' "the faulting instruction at pc"
expect "$work/gdb.txt" 'Program terminated with signal SIGILL' "the end with the fault's signal"
[ "$sim_status" = 3 ] || fail "gap8sim's status $sim_status, expected 3"
echo "fault under GDB: SIGILL stop at the instruction, then terminated with SIGILL; status 3"
