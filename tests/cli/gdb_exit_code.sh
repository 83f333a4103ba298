#!/bin/sh
# The program's exit code reaches GDB (W03: "exited with code 03") and gap8sim's status is the program's, as
# without --gdb.
# usage: gdb_exit_code.sh GAP8SIM EXIT_WITH_3_ELF WORK_DIR
set -u
sim=$1 elf=$2 work=$3
. "$(dirname "$0")/gdb_lib.sh"
need_gdb
"$sim" exec "$elf" >/dev/null 2>&1
plain=$?
start_sim exec "$elf"
run_gdb "$work/gdb.txt" "$elf" -ex 'continue'
wait_sim
expect "$work/gdb.txt" 'exited with code 03' "GDB hears the exit code"
[ "$sim_status" = "$plain" ] || fail "gap8sim's status $sim_status, $plain without --gdb"
echo "exit code 3 reached GDB; gap8sim's status $sim_status as without --gdb"
