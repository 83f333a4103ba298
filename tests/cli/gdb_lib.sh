# Helpers of the GDB tests (sourced): start gap8sim with --gdb on a port the system chooses, find the port
# in its stderr, run gdb-multiarch in batch mode, and fail (never hang) if the server does not answer.
# Sets: sim_pid, port. Needs: work (the folder); sourcing it empties the folder, enters it and names gap8sim's
# stdout and stderr files in it (out, err).

rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
out=$work/sim_out.txt err=$work/sim_err.txt

# need_gdb: the test is skipped (77) where gdb-multiarch is not installed.
need_gdb() {
    command -v gdb-multiarch >/dev/null || { echo "SKIPPED: gdb-multiarch is not installed"; exit 77; }
}

fail() {
    echo "FAIL: $*"
    for f in "$work"/*.txt; do echo "--- $f"; tail -40 "$f"; done
    [ -n "${sim_pid:-}" ] && kill "$sim_pid" 2>/dev/null
    exit 1
}

# start_sim ARGS...: gap8sim ARGS --gdb 127.0.0.1:0 in the background; waits (10 s at most) for the port.
start_sim() {
    "$sim" "$@" --gdb 127.0.0.1:0 >"$out" 2>"$err" &
    sim_pid=$!
    port=""
    n=0
    while [ -z "$port" ] && [ $n -lt 100 ]; do
        port=$(sed -n 's/^gap8sim: waiting for GDB on 127\.0\.0\.1:\([0-9]*\).*/\1/p' "$err" | head -1)
        if [ -z "$port" ]; then
            kill -0 "$sim_pid" 2>/dev/null || fail "gap8sim ended before it listened"
            sleep 0.1
        fi
        n=$((n + 1))
    done
    [ -n "$port" ] || fail "gap8sim never said where it listens"
}

# run_gdb LOG ELF GDB-ARGS...: gdb-multiarch in batch mode against the server, at most 120 s.
run_gdb() {
    gdb_log=$1 gdb_elf=$2
    shift 2
    timeout 120 gdb-multiarch -batch -nx -ex 'set architecture riscv:rv32' -ex "set remotetimeout 20" \
        -ex "file $gdb_elf" -ex "target remote 127.0.0.1:$port" "$@" >"$gdb_log" 2>&1
    rc=$?
    [ $rc = 124 ] && fail "gdb-multiarch did not finish in 120 s"
    return 0
}

# wait_sim: gap8sim's exit status (it must end within 60 s); sets sim_status.
wait_sim() {
    n=0
    while kill -0 "$sim_pid" 2>/dev/null && [ $n -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
    if kill -0 "$sim_pid" 2>/dev/null; then
        kill "$sim_pid"
        fail "gap8sim did not end after the session"
    fi
    wait "$sim_pid"
    sim_status=$?
    sim_pid=""
}

# expect FILE REGEX WHAT: FILE has a line matching REGEX (grep -E).
expect() { grep -Eq "$2" "$1" || fail "$3 (no line matching '$2' in $(basename "$1"))"; }
