#!/bin/sh
# The CLI tests' one shell helper: runs a command and checks its exit status and that its output (stdout and
# stderr together) matches an extended regular expression, either on one line (so that ^ and $ anchor at a
# line's ends) or across lines, the output's newlines read as spaces (so that a pattern may span lines);
# prints the output either way.
# usage: expect_output.sh STATUS REGEX COMMAND [ARG...]
set -u
want=$1 regex=$2
shift 2
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" != "$want" ]; then
  echo "FAIL: exit status $rc, expected $want" >&2
  exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex" && ! printf '%s\n' "$out" | tr '\n' ' ' | grep -Eq -- "$regex"; then
  echo "FAIL: output does not match: $regex" >&2
  exit 1
fi
