#!/bin/sh
# SIGINT or SIGTERM at random moments of `gap8sim run --trace-dir D --json`, mostly while the files are
# being written: D holds all five files or none (and no temporary), and the status printed (stdout's
# "status", report.json's) is the status the process returned.
# usage: trace_dir_signals.sh GAP8SIM WORK_DIR CASES [FRAMES]
# KEEP_GOING=1: run every case and count the failures instead of stopping at the first.
set -u
sim=$1 work=$2 cases=$3 frames=${4:-20}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
files="power.rld power.csv power_tidy.csv power.svg report.json"
rand() { od -An -N2 -tu2 /dev/urandom | tr -d ' '; } # 0..65535
status_of() { sed -n 's/^  "status": \([0-9]*\),*$/\1/p' "$1" | head -1; }
bad() { echo "FAIL (case $i, SIG$sig, status $rc, $present of the five files): $*"; return 1; }

one_case() {
    rm -rf D out.json err.txt
    sig=INT
    [ $(($(rand) % 2)) = 0 ] && sig=TERM
    env --default-signal=INT "$sim" run --network resblock --gamma 0.125 --no-bypass --frames "$frames" \
        --trace-dir D --json >out.json 2>err.txt &
    pid=$!
    if [ $((i % 4)) = 0 ]; then
        # Any moment of the run: 0 to 2.5 s after the start.
        sleep "$(($(rand) % 3)).$(printf %03d $(($(rand) % 500)))"
    else
        # While the files are written: once the first temporary shows, 0 to 59 ms later (the write phase of
        # a short run lasts tens of ms).
        n=0
        while ! ls D 2>/dev/null | grep -q 'partial\|staged' && kill -0 $pid 2>/dev/null && [ $n -lt 2000 ]; do
            sleep 0.005
            n=$((n + 1))
        done
        sleep "0.$(printf %03d $(($(rand) % 60)))"
    fi
    kill -"$sig" $pid 2>/dev/null && delivered=$((delivered + 1))
    wait $pid
    rc=$?
    present=0
    for f in $files; do [ -e "D/$f" ] && present=$((present + 1)); done
    [ "$present" = 0 ] || [ "$present" = 5 ] || { bad "part of the set"; return 1; }
    leftovers=$(ls -A D 2>/dev/null | grep -v '^power\.rld$\|^power\.csv$\|^power_tidy\.csv$\|^power\.svg$\|^report\.json$')
    [ -z "$leftovers" ] || { bad "left $leftovers"; return 1; }
    # 143/130 by the default action: the signal came before gap8sim had set its handlers (nothing written).
    early=0
    [ "$rc" = 143 ] && [ ! -s out.json ] && [ "$present" = 0 ] && early=1
    [ "$rc" = 0 ] || [ "$rc" = 130 ] || [ "$early" = 1 ] || { bad "unexpected status"; return 1; }
    printed=$(status_of out.json)
    [ -z "$printed" ] || [ "$printed" = "$rc" ] || { bad "stdout says status $printed"; return 1; }
    if [ "$present" = 5 ]; then
        [ "$(status_of D/report.json)" = "$rc" ] || { bad "report.json says status $(status_of D/report.json)"; return 1; }
        [ -n "$printed" ] || { bad "five files but no report on stdout"; return 1; }
        all=$((all + 1))
    else
        [ "$rc" = 130 ] || [ "$early" = 1 ] || { bad "no files"; return 1; }
        none=$((none + 1))
    fi
    [ "$rc" = 0 ] && ok=$((ok + 1))
    [ "$rc" = 130 ] && interrupted=$((interrupted + 1))
    return 0
}

all=0 none=0 ok=0 interrupted=0 failed=0 delivered=0 i=0
while [ $i -lt "$cases" ]; do
    i=$((i + 1))
    if ! one_case; then
        failed=$((failed + 1))
        [ "${KEEP_GOING:-0}" = 1 ] || { ls -la D; tail -3 err.txt; exit 1; }
    fi
done
echo "$cases signals ($delivered reached the process before it ended): all five files $all, none $none (status 0: $ok, status 130: $interrupted), failed $failed"
[ "$failed" = 0 ]
