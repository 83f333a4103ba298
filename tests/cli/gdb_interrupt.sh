#!/bin/bash
# Ctrl-C (0x03) from the client while the SoC runs a program that never ends: the server sees it at once and
# the SoC stops before the next instruction, a T02 stop reply naming the FC; then `k` ends gap8sim with 130.
# usage: gdb_interrupt.sh GAP8SIM SPIN_ELF WORK_DIR
set -u
sim=$1 elf=$2 work=$3
. "$(dirname "$0")/gdb_lib.sh"
. "$(dirname "$0")/gdb_client.bash"
start_sim exec "$elf"
exec 3<>"/dev/tcp/127.0.0.1/$port" || fail "cannot connect"
send "$(pkt 'vCont;c')"; want "vCont;c is acked" '+'
sleep 0.5
send $'\x03'; want "Ctrl-C stops the SoC: SIGINT on the FC" '$T02thread:1;#??'
send "$(pkt 'p20')"; want "p is acked" '+'
want "the pc where it stopped" '$????????#??'
send "$(pkt 'k')"; want "k is acked" '+'
exec 3>&-
wait_sim
[ "$sim_status" = 130 ] || fail "gap8sim's status $sim_status, expected 130"
expect "$err" 'killed by GDB' "the kill message"
echo "Ctrl-C stopped the running SoC (T02 on the FC), k ended it with 130"
