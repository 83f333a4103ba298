#!/bin/sh
# expect_output.sh checks what it says: a line-anchored pattern and a pattern across lines both match, a
# wrong status or a pattern the output lacks fails.
# usage: expect_output_check.sh EXPECT_OUTPUT_SH
expect="sh $1"
fail=0
check() { # WANT_RC STATUS REGEX COMMAND...
  want=$1
  shift
  $expect "$@" > /dev/null 2>&1
  rc=$?
  if [ "$rc" != "$want" ]; then
    echo "FAIL: expect_output.sh $* returned $rc, expected $want"
    fail=1
  fi
}
check 0 0 '^second line$' printf 'first line\nsecond line\n'
check 0 0 'first line second' printf 'first line\nsecond line\n'
check 0 3 '^oops$' sh -c 'echo oops >&2; exit 3'
check 1 0 '^line$' printf 'a line\n'
check 1 0 'nowhere' printf 'first line\nsecond line\n'
check 1 2 'line' printf 'first line\n'
[ $fail = 0 ] && echo "ok: expect_output.sh"
exit $fail
