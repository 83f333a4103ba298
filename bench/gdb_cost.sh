#!/bin/sh
# What --gdb costs: host instructions (callgrind, the whole process) of `gap8sim exec PROG.elf` without
# --gdb, with a gdb-multiarch client attached that continues to the end, and with a breakpoint set that never
# hits (at an address no core reaches). bench/README.md, "The cost of --gdb".
# usage: bench/gdb_cost.sh GAP8SIM PROG.elf OUT_DIR
set -eu
sim=$1 elf=$2 out=$3
mkdir -p "$out"
name=$(basename "$elf" .elf)
ir() { callgrind_annotate "$1" 2>/dev/null | sed -n 's/^\([0-9,]*\) .*PROGRAM TOTALS.*/\1/p'; }

valgrind --tool=callgrind --callgrind-out-file="$out/$name.off.cg" "$sim" exec "$elf" >/dev/null 2>&1 || true
echo "$name off: $(ir "$out/$name.off.cg")"

for mode in continue breakpoint; do
    rm -f "$out/$name.$mode.err"
    valgrind --tool=callgrind --callgrind-out-file="$out/$name.$mode.cg" "$sim" exec "$elf" --gdb 127.0.0.1:0 \
        >/dev/null 2>"$out/$name.$mode.err" &
    pid=$!
    port=""
    while [ -z "$port" ]; do
        sleep 0.5
        port=$(sed -n 's/^gap8sim: waiting for GDB on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$out/$name.$mode.err")
    done
    extra=""
    [ "$mode" = breakpoint ] && extra="-ex 'break *0x1c07fff0'" # the top of L2: no code there
    eval timeout 3600 gdb-multiarch -batch -nx -ex "'set architecture riscv:rv32'" -ex "'target remote :$port'" \
        $extra -ex continue >"$out/$name.$mode.gdb" 2>&1
    wait "$pid" || true
    echo "$name $mode: $(ir "$out/$name.$mode.cg")"
done
