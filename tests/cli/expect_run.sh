#!/bin/sh
# Runs a command and checks its exit code and that its output (stdout and stderr together, newlines
# read as spaces, so that a pattern may span lines) matches an extended regular expression; prints the
# output either way.
# usage: expect_run.sh EXIT_CODE REGEX COMMAND [ARG...]
set -u
want=$1 regex=$2
shift 2
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" != "$want" ]; then
  echo "FAIL: exit code $rc, expected $want" >&2
  exit 1
fi
if ! printf '%s\n' "$out" | tr '\n' ' ' | grep -Eq -- "$regex"; then
  echo "FAIL: output does not match: $regex" >&2
  exit 1
fi
