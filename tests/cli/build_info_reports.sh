#!/bin/sh
# Every report carries the version and commit that --version prints: exec's summary and --json, run's text
# and --json, the trace set's report.json, trace info --json, plan --json, infer --json.
# usage: build_info_reports.sh GAP8SIM WORK_DIR HELLO.elf
set -u
bin=$1 work=$2 elf=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
line=$("$bin" --version) || exit 1
version=$(printf '%s' "$line" | sed -n 's/^gap8sim \([^ ]*\) (commit \([^)]*\))$/\1/p')
commit=$(printf '%s' "$line" | sed -n 's/^gap8sim \([^ ]*\) (commit \([^)]*\))$/\2/p')
[ -n "$version" ] && [ -n "$commit" ] || { echo "FAIL: --version printed '$line'" >&2; exit 1; }
fields="\"gap8sim\": { \"version\": \"$version\", \"commit\": \"$commit\" }"
fail=0
# The JSON, newlines and runs of spaces folded, must hold the fields.
has_fields() { # FILE WHAT
  tr '\n' ' ' < "$1" | sed 's/  */ /g' | grep -qF "$fields" || { echo "FAIL: $2 lacks $fields" >&2; fail=1; }
}
"$bin" exec "$elf" --json > exec.json; has_fields exec.json "exec --json"
"$bin" exec "$elf" > /dev/null 2> exec.txt
grep -qF -- "---- gap8sim $version (commit $commit) summary ----" exec.txt || { echo "FAIL: exec's summary" >&2; fail=1; }
"$bin" run --gamma 0.125 --no-bypass --trace-dir tr --sample-rate 1000 --json > run.json; has_fields run.json "run --json"
has_fields tr/report.json "the trace set's report.json"
"$bin" run --gamma 0.125 --no-bypass --max-cycles 1000 > run.txt 2> /dev/null
[ "$(head -n 1 run.txt)" = "gap8sim  $version (commit $commit)" ] || { echo "FAIL: run's text report starts '$(head -n 1 run.txt)'" >&2; fail=1; }
"$bin" trace info tr/power.rld --json > info.json; has_fields info.json "trace info --json"
"$bin" plan --gamma 0.5 --json > plan.json; has_fields plan.json "plan --json"
"$bin" plan --all --json > plan_all.json; has_fields plan_all.json "plan --all --json"
"$bin" infer --gamma 0.125 --no-bypass --json > infer.json; has_fields infer.json "infer --json"
[ $fail -eq 0 ] && echo "ok: every report says gap8sim $version (commit $commit)"
exit $fail
