#!/bin/sh
# "Options every command takes" (gap8sim --help) holds for every command: each takes --help and --quiet
# (-q), and those the help says take the platform's options list them.
# usage: common_options.sh GAP8SIM
set -u
bin=$1
fail=0
"$bin" --help > top.txt || true
grep -q "Options every command takes: --help (-h), --quiet (-q" top.txt || { echo "FAIL: the help's line changed" >&2; fail=1; }
for cmd in exec run plan infer print-config "trace info" "trace convert" "trace plot" "trace synth" "trace compare"; do
  # shellcheck disable=SC2086
  out=$("$bin" $cmd --help --quiet 2>&1) || { echo "FAIL: $cmd --help --quiet: exit $?" >&2; fail=1; }
  printf '%s\n' "$out" | grep -q -- "--quiet" || { echo "FAIL: $cmd --help does not list --quiet" >&2; fail=1; }
  printf '%s\n' "$out" | grep -q -- "-h \[ --help \]" || { echo "FAIL: $cmd --help does not list --help" >&2; fail=1; }
done
for cmd in exec run plan print-config; do
  out=$("$bin" $cmd --help 2>&1)
  for opt in --config --param --opp --fc-mhz --cl-mhz --vdd --fc-vdd --cl-vdd --print-config; do
    printf '%s\n' "$out" | grep -q -- "$opt " || { echo "FAIL: $cmd --help does not list $opt" >&2; fail=1; }
  done
done
[ $fail -eq 0 ] && echo "ok: every command takes what the help says"
exit $fail
