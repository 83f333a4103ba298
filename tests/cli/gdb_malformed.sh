#!/bin/bash
# A client that misbehaves, then a real GDB session on the same server: bad checksums, garbage between
# packets, a non-hex checksum, an overlong packet, a truncated one, unknown packets, and a disconnect in the
# middle of a packet. The server answers `-` to each bad packet and the empty packet to each unknown one,
# the SoC stays stopped where it was, and gdb-multiarch then runs the program to its end with exit code 0.
# usage: gdb_malformed.sh GAP8SIM HELLO_ELF WORK_DIR
set -u
sim=$1 elf=$2 work=$3
. "$(dirname "$0")/gdb_lib.sh"
need_gdb

. "$(dirname "$0")/gdb_client.bash"

start_sim exec "$elf"
exec 3<>"/dev/tcp/127.0.0.1/$port" || fail "cannot connect"
send '$qSupported#00'; want "a bad checksum" '-'
send 'garbage between packets, an ack +' # no answer: noise between packets is ignored
send "$(pkt '?')"; want "a good packet is acked" '+'
want "the stop reply" '$T05thread:1;#??'
send '$?#zz'; want "a checksum that is not hex" '-'
send "\$$(head -c 20000 /dev/zero | tr '\0' 'a')#00"; want "an overlong packet" '-'
send "\$qSupp$(pkt 'g')"; want "a truncated packet" '-'
want "the packet after it" '+'
want "the registers" '$????????????????*#??'
send "$(pkt 'vFooBar')"; want "an unknown packet is acked" '+'
want "the empty reply" '$#00'
send "$(pkt 'qNoSuchQuery:1234')"; want "an unknown query is acked" '+'
want "the empty reply" '$#00'
send "$(pkt 'm1c000000,zz')"; want "a malformed m is acked" '+'
want "an error" '$E01#??'
send "$(pkt 'Z0,1c000000')"; want "a Z without a kind is acked" '+'
want "the empty reply" '$#00'
send '$qSupported:multiprocess+;swbre' # and leave in the middle of it
exec 3>&-
sleep 0.5
kill -0 "$sim_pid" 2>/dev/null || fail "gap8sim ended when the client left"

run_gdb "$work/gdb.txt" "$elf" -ex 'info threads' -ex 'p/x $pc' -ex 'continue'
wait_sim
expect "$work/gdb.txt" 'Thread 1 \(fc: running, cycle 0\)' "the second client finds the SoC where it was"
expect "$work/gdb.txt" 'exited normally' "the program ran to its end"
expect "$out" 'Hello' "the program's output"
[ "$sim_status" = 0 ] || fail "gap8sim's status $sim_status"
expect "$err" 'GDB client disconnected' "the server saw the first client leave"
echo "malformed packets answered as the protocol says ($(grep -c '^<<' "$client_log") replies checked); a real session then ran the program to exit 0"
