#!/bin/sh
# runs/ is what make_runs.sh writes, and the golden baseline holds one run per run file of runs/ and only
# those: a run file edited by hand, added, renamed or left out of the baseline fails here.
# usage: runs_complete.sh TESTS_GOLDEN_DIR WORK_DIR
set -u
dir=$1 work=$2
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
bash "$dir/make_runs.sh" "$work/runs" || fail "make_runs.sh"
diff -r "$work/runs" "$dir/runs" || fail "runs/ is not what make_runs.sh writes"
ls "$dir/runs" | sed -n 's/\.yaml$//p' | sort > "$work/files"
grep -o '"run_file": "runs/[^"]*"' "$dir/baseline.json" | sed 's/.*"runs\/\(.*\)\.yaml"/\1/' | sort > "$work/runs.txt"
diff "$work/files" "$work/runs.txt" || fail "the baseline's runs (right) are not runs/*.yaml (left)"
n=$(wc -l < "$work/files")
[ "$n" -eq 54 ] || fail "$n run files, expected 54 (24 networks and 3 network files, two clock settings each)"
echo "ok: $n run files, as make_runs.sh writes them, each in the baseline"
