#!/bin/sh
# What `run --trace-dir` refuses before it simulates, and the outputs it writes in place. Each case says what
# it shows; a case that needs what this host lacks (mount, chattr, /dev/full) says it is skipped.
# usage: trace_dir_checks.sh GAP8SIM WORK_DIR
set -u
sim=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
small="--network resblock --gamma 0.125 --no-bypass"
fail() { echo "FAIL: $*"; echo "--- output"; cat out.txt; exit 1; }
# expect CODE REGEX SECONDS -- command...: the exit code, the message, and that it took under SECONDS.
expect() {
    code=$1 re=$2 limit=$3
    shift 3
    start=$(date +%s)
    "$@" >out.txt 2>&1
    rc=$?
    took=$(($(date +%s) - start))
    [ "$rc" = "$code" ] || fail "'$*' returned $rc, expected $code"
    grep -q -- "$re" out.txt || fail "'$*' does not say: $re"
    [ "$took" -le "$limit" ] || fail "'$*' took $took s: the check is not before the run"
    echo "ok: $(grep -m1 -- "$re" out.txt | cut -c1-160)"
}

# Item 5: a calibration in its range whose currents the logger cannot store fails at once, no folder made.
expect 2 "beyond the logger's high range" 5 "$sim" run $small -p power.calibration.dynamic_scale=1000 --trace-dir scale
[ ! -e scale ] || fail "the refused run created its folder"
# Item 9: a trace that cannot fit in memory is refused up front, saying what to lower.
expect 2 "lower --sample-rate or --frames" 5 "$sim" run --cl-mhz 1 --frames 1000 --trace-dir huge
[ ! -e huge ] || fail "the refused run created its folder"
# Item 12: a refused input creates no folder.
expect 2 "no-such.pgm" 5 "$sim" run $small --input no-such.pgm --trace-dir x/y
[ ! -e x ] || fail "--trace-dir x/y was created for a refused input"
# A file where the folder should be (works as root, unlike a read-only mode).
echo x >plain
expect 2 "plain: cannot create the folder: Not a directory" 5 "$sim" run $small --trace-dir plain
expect 2 "Not a directory" 5 "$sim" run $small --trace-dir plain/sub
# An immutable folder (root cannot write it either), if the filesystem has the attribute.
mkdir ro
if chattr +i ro 2>/dev/null; then
    expect 2 "Operation not permitted" 5 "$sim" run $small --trace-dir ro
    chattr -i ro
else
    echo "skipped: chattr +i (not supported here)"
fi
# A full filesystem: a 64 KiB tmpfs, filled, if this host lets us mount one.
mkdir full
if mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
    dd if=/dev/zero of=full/fill bs=4096 count=100 2>/dev/null
    expect 2 "No space left on device" 5 "$sim" run $small --trace-dir full
    umount full
else
    echo "skipped: a full tmpfs (mount not permitted here)"
fi
# Item 3: outputs that are devices or FIFOs are written in place, never replaced by a regular file.
mkdir dev
ln -s /dev/null dev/power.svg
mkfifo dev/power.csv
cat dev/power.csv >fifo.txt &
reader=$!
"$sim" run $small --trace-dir dev >out.txt 2>&1 || fail "a run with a /dev/null and a FIFO output failed"
wait $reader
[ -L dev/power.svg ] && [ -c dev/power.svg ] || fail "dev/power.svg (-> /dev/null) was replaced"
[ -p dev/power.csv ] || fail "the FIFO dev/power.csv was replaced"
head -1 fifo.txt | grep -q "RocketLogger CSV File" || fail "the FIFO did not get the CSV"
[ -f dev/power.rld ] && [ -f dev/report.json ] || fail "the regular files are missing"
echo "ok: a /dev/null and a FIFO among the outputs are written in place"
if [ -e /dev/full ]; then
    mkdir devfull
    ln -s /dev/full devfull/power.svg
    expect 2 "power.svg: write error.*No space left on device" 60 "$sim" run $small --trace-dir devfull
    [ -c devfull/power.svg ] || fail "devfull/power.svg (-> /dev/full) was replaced"
    [ ! -e devfull/power.rld ] || fail "a failed set left power.rld"
else
    echo "skipped: /dev/full (absent)"
fi
# Item 4: a planted FILE.partial symlink is not followed.
echo "keep me" >victim
mkdir planted
for f in power.rld power.csv power_tidy.csv power.svg report.json; do ln -s ../victim planted/$f.partial; done
"$sim" run $small --trace-dir planted >out.txt 2>&1 || fail "a run beside planted .partial links failed"
[ "$(cat victim)" = "keep me" ] || fail "the planted link's target was overwritten"
echo "ok: planted .partial symlinks are not followed"
# trace plot/synth -o too: a /dev/null output stays a device, a planted link is not followed.
ln -s /dev/null synth.csv
"$sim" trace synth synth.csv --samples 100 >out.txt 2>&1 || fail "trace synth to /dev/null failed"
[ -c synth.csv ] || fail "trace synth replaced its /dev/null output"
ln -s victim plot.svg.partial
"$sim" trace plot dev/power.rld -o plot.svg >out.txt 2>&1 || fail "trace plot failed"
[ "$(cat victim)" = "keep me" ] || fail "trace plot followed a planted link"
echo "ok: trace synth and trace plot -o"
# Memory exhaustion is an error with a status and a message, never an abort nor a bare std::bad_alloc: a run
# under a small address-space limit (25 MB: the run's own allocations fail).
if ! (ulimit -v 25000 && "$sim" --help >/dev/null 2>&1); then
    echo "skipped: ulimit -v (this build cannot start under an address-space limit: a sanitizer's shadow memory)"
    exit 0
fi
(ulimit -v 25000 && "$sim" run $small --frames 20 --trace-dir oom) >out.txt 2>&1
rc=$?
[ "$rc" = 2 ] || fail "under ulimit -v 25000 the run returned $rc, expected 2"
grep -q "out of memory: the host could not allocate\|the power trace reached" out.txt || fail "under ulimit -v: no clear message"
grep -q "terminate called\|std::bad_alloc" out.txt && fail "under ulimit -v an exception leaked"
echo "ok: under ulimit -v 25000: status 2, $(tail -1 out.txt | cut -c1-120)"
