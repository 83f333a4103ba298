#!/bin/sh
# gap8sim run --gdb on the tiny network (resblock 0.125, no by-pass) with gdb-multiarch and the layer
# runner's ELF: stop on cluster core 3 (thread 5) when the layer loop reaches layer 2, then in that layer's
# kernel (pulp_nn_conv_Ho_parallel) on the same core, read its registers and the layer index, and continue to
# the end; the report's per-layer cycles are those of the run without GDB.
# usage: gdb_run_session.sh GAP8SIM RUNNER_ELF RUN_FILE WORK_DIR
set -u
sim=$1 elf=$2 run_file=$3 work=$4
. "$(dirname "$0")/gdb_lib.sh"
need_gdb

"$sim" run "$run_file" >plain.txt 2>plain_err.txt || fail "the plain run failed"
start_sim run "$run_file"
run_gdb "$work/gdb.txt" "$elf" -ex 'set print frame-arguments none' \
    -ex 'break network_run.c:39 thread 5 if i == 2' -ex 'continue' \
    -ex 'printf "layer %d on thread %d\n", i, $_thread' \
    -ex 'break pulp_nn_conv_Ho_parallel thread 5' -ex 'continue' \
    -ex 'bt' -ex 'info registers mhartid sp a0' -ex 'info threads' \
    -ex 'delete' -ex 'continue'
wait_sim
g=$work/gdb.txt
expect "$g" 'Thread 5 hit Breakpoint 1, network_run' "the layer loop on core 3"
expect "$g" '^layer 2 on thread 5' "stopped at layer 2 on thread 5 (cluster core 3)"
expect "$g" 'Thread 5 hit Breakpoint 2, pulp_nn_conv_Ho_parallel' "the kernel of layer 2 on core 3"
expect "$g" 'run_layer' "the backtrace through run_layer"
expect "$g" '^mhartid +0x3[[:space:]]' "core 3's mhartid"
expect "$g" 'Thread 5 \(cl3: running' "thread 5 is cl3"
expect "$g" 'exited normally' "the network ran to its end"
[ "$sim_status" = 0 ] || fail "gap8sim's status $sim_status"
grep -E '^[0-9] ' plain.txt >plain_layers.txt
grep -E '^[0-9] ' "$out" >gdb_layers.txt
[ -s plain_layers.txt ] || fail "no per-layer table in the plain run"
cmp -s plain_layers.txt gdb_layers.txt || { diff plain_layers.txt gdb_layers.txt; fail "the layers under GDB differ"; }
echo "run --gdb: stopped in layer 2's kernel on cluster core 3 (thread 5); $(wc -l <plain_layers.txt) layer rows equal to the plain run's"
