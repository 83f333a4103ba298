#!/bin/sh
# cmake/BuildCommit.cmake: the commit of the source, rewritten only when it changes (so that a build after a
# commit recompiles the one generated file, and a build without one rebuilds nothing), "-dirty" for changed
# tracked files, "unknown" outside git.
# usage: build_commit.sh CMAKE BuildCommit.cmake WORK_DIR
set -u
cmake=$1 script=$2 work=$3
rm -rf "$work" && mkdir -p "$work/src" && cd "$work" || exit 1
fail=0
# The work folder is inside the project's own checkout: git must not find that one.
GIT_CEILING_DIRECTORIES=$work
export GIT_CEILING_DIRECTORIES
gen() { "$cmake" -DSOURCE_DIR="$work/src" -DOUT="$work/out.cpp" -DVERSION=1.2.3 -P "$script"; }
commit_of() { sed -n 's/.*build_commit() { return "\(.*\)"; }/\1/p' out.cpp; }
gen
[ "$(commit_of)" = unknown ] || { echo "FAIL: outside git: '$(commit_of)'" >&2; fail=1; }
grep -q 'build_version() { return "1.2.3"; }' out.cpp || { echo "FAIL: no version" >&2; fail=1; }
if command -v git > /dev/null; then
  g() { git -C src -c user.name=t -c user.email=t@example.com "$@"; }
  g init -q && echo a > src/a && g add a && g commit -q -m one
  gen
  first=$(g rev-parse --short=7 HEAD)
  [ "$(commit_of)" = "$first" ] || { echo "FAIL: '$(commit_of)', expected $first" >&2; fail=1; }
  touch -d '2000-01-01' out.cpp
  gen
  [ "$(find out.cpp -newermt '2000-01-02' | wc -l)" -eq 0 ] || { echo "FAIL: rewritten with the same commit" >&2; fail=1; }
  echo b > src/a
  gen
  [ "$(commit_of)" = "$first-dirty" ] || { echo "FAIL: '$(commit_of)', expected $first-dirty" >&2; fail=1; }
  g commit -q -am two
  gen
  second=$(g rev-parse --short=7 HEAD)
  [ "$(commit_of)" = "$second" ] && [ "$second" != "$first" ] || { echo "FAIL: '$(commit_of)' after a commit, expected $second" >&2; fail=1; }
fi
[ $fail -eq 0 ] && echo "ok: the commit file follows the commit"
exit $fail
