#!/bin/sh
# .rld headers at the edges of their fields: a sample count of 2^64 - 1 is refused (the block count check is
# done in 128 bits, not wrapped in 64), and a legal block size of 2^32 - 1 in a header-only file converts to
# an .rld of the logger's blocks (with a warning) instead of reserving 154 GB for one block.
# Usage: rld_header_bounds.sh GAP8SIM WORKDIR
set -u
sim=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
failed=0

# expect CODE PATTERN CMD...: runs CMD, checks its exit code and that stderr matches PATTERN (grep -E).
expect() {
  code=$1 pattern=$2
  shift 2
  "$@" >out.txt 2>err.txt
  rc=$?
  if [ "$rc" -ne "$code" ] || ! grep -Eq -- "$pattern" err.txt; then
    echo "FAIL: $* -> exit $rc (expected $code), stderr: $(cat err.txt)"
    failed=1
  fi
}
# patch FILE OFFSET BYTES: writes the octal-escaped BYTES at OFFSET.
patch() { printf "$3" | dd of="$1" bs=1 seek="$2" conv=notrunc 2>/dev/null; }

"$sim" trace synth s.rld --samples 200 --rate 100 || exit 1 # blocks of 100 samples
header=$(od -An -tu2 -j6 -N2 s.rld | tr -d ' ')
head -c "$header" s.rld >empty.rld
patch empty.rld 12 '\000\000\000\000'                 # block_count 0
patch empty.rld 16 '\000\000\000\000\000\000\000\000' # sample_count 0
"$sim" trace info empty.rld >/dev/null 2>&1 || { echo "FAIL: a header-only file does not open"; failed=1; }

cp empty.rld wrap.rld
patch wrap.rld 16 '\377\377\377\377\377\377\377\377' # 2^64 - 1 samples
expect 2 "wrap.rld: byte 12: inconsistent number of samples: sample_count 18446744073709551615 needs \
184467440737095517 blocks of 100, block_count is 0" "$sim" trace info wrap.rld
expect 2 "wrap.rld: byte 12: inconsistent number of samples" "$sim" trace convert wrap.rld x.csv

cp empty.rld huge.rld
patch huge.rld 8 '\377\377\377\377' # blocks of 2^32 - 1 samples
expect 0 "warning: huge.rld: its block size of 4294967295 samples is more than an .rld writer writes \
\(64000\); out.rld is written in blocks of 100 samples" "$sim" trace convert huge.rld out.rld
"$sim" trace info out.rld --json >info.json 2>&1 || { echo "FAIL: info out.rld: $(cat info.json)"; failed=1; }
grep -q '"data_block_size": 100,' info.json || { echo "FAIL: out.rld's block size: $(cat info.json)"; failed=1; }
grep -q '"sample_count": 0,' info.json || { echo "FAIL: out.rld's sample count: $(cat info.json)"; failed=1; }
# To a CSV the block size is only a column: nothing is reserved, nothing to warn about.
"$sim" trace convert huge.rld out.csv 2>err.txt || { echo "FAIL: convert to CSV: $(cat err.txt)"; failed=1; }
grep -q warning err.txt && { echo "FAIL: convert to CSV warned: $(cat err.txt)"; failed=1; }

[ "$failed" -eq 0 ] && echo "rld header bounds ok"
exit "$failed"
