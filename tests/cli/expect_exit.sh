#!/bin/sh
# Runs a command and checks its exit status and that its output (stdout and stderr) matches an extended
# regular expression; prints the output either way.
# usage: expect_exit.sh STATUS REGEX COMMAND [ARG...]
expected=$1 regex=$2
shift 2
out=$("$@" 2>&1)
status=$?
printf '%s\n' "$out"
if [ "$status" -ne "$expected" ]; then
  echo "FAIL: exit status $status, expected $expected" >&2
  exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then
  echo "FAIL: output does not match: $regex" >&2
  exit 1
fi
