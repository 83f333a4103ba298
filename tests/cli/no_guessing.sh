#!/bin/sh
# An option is given in full or it is unknown: `run --trace insn:x.trace` (exec's spelling) must not become
# --trace-dir and make a folder named insn:x.trace.
# usage: no_guessing.sh GAP8SIM WORK_DIR
set -u
bin=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$bin" run --gamma 0.125 --no-bypass --max-cycles 1000 --trace insn:x.trace > out.txt 2> err.txt
rc=$?
cat err.txt
fail=0
[ "$rc" -eq 2 ] || { echo "FAIL: exit $rc, expected 2" >&2; fail=1; }
grep -q "unrecognised option '--trace' (did you mean --trace-dir?)" err.txt ||
  { echo "FAIL: stderr does not name --trace and suggest --trace-dir" >&2; fail=1; }
[ ! -e insn:x.trace ] || { echo "FAIL: a folder insn:x.trace was made" >&2; fail=1; }
# The same for a prefix of a switch and of a value option of another command.
"$bin" plan --gam 0.5 > /dev/null 2>&1 && { echo "FAIL: plan --gam was taken as --gamma" >&2; fail=1; }
"$bin" exec --max 5 x.elf 2> err.txt; grep -q "unrecognised option '--max'" err.txt ||
  { echo "FAIL: exec --max was not refused" >&2; cat err.txt; fail=1; }
[ $fail -eq 0 ] && echo "ok: no prefix is guessed"
exit $fail
