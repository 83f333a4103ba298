#!/bin/sh
# gap8sim trace refuses bad options and bad inputs with exit code 2 and a message naming the option, or the
# file with its line/column or byte offset, and the rule; no output file or .partial is left behind.
# Usage: trace_errors.sh GAP8SIM WORKDIR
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

"$sim" trace synth s.rld --samples 200 --rate 100 || exit 1

# Numeric options: parsed with their range, never wrapped or truncated.
expect 2 "--samples: '-1' is not a whole number from 1 to 1000000" "$sim" trace synth x.rld --samples -1
expect 2 "--samples: '0' is not" "$sim" trace synth x.rld --samples 0
expect 2 "--samples: '1000001' is not" "$sim" trace synth x.rld --samples 1000001
expect 2 "--rate: '0' is not a whole number from 1 to 64000" "$sim" trace synth x.rld --rate 0
expect 2 "--rate: '64001' is not" "$sim" trace synth x.rld --rate 64001
expect 2 "--file-version: '65539' is not a whole number from 3 to 4" "$sim" trace synth x.rld --file-version 65539
expect 2 "--file-version: '65539' is not a whole number from 3 to 4" "$sim" trace convert s.rld x.rld --file-version 65539
expect 2 "--file-version: '2' is not" "$sim" trace convert s.rld x.rld --file-version 2
expect 2 "--width: '-5' is not a whole number from 300 to 8192" "$sim" trace plot s.rld -o x.svg --width -5
expect 2 "--height: '100000' is not a whole number from 200 to 8192" "$sim" trace plot s.rld -o x.svg --height 100000
expect 2 "--width: '1e3' is not" "$sim" trace plot s.rld -o x.svg --width 1e3
ls x.* >/dev/null 2>&1 && { echo "FAIL: a refused command left $(ls x.*)"; failed=1; }

# plot -o is checked before the inputs are read: the output error wins over the missing input.
expect 2 "nodir/p.svg: cannot open for writing: No such file or directory" \
  "$sim" trace plot missing.rld -o nodir/p.svg
expect 2 "nodir/x.rld: cannot open for writing: No such file or directory" "$sim" trace convert missing.csv nodir/x.rld
# A directory as OUT is refused before anything is written, and leaves no temporary.
mkdir -p outdir/inside
expect 2 "outdir: cannot open for writing: Is a directory" "$sim" trace plot s.rld -o outdir
ls outdir.*.partial >/dev/null 2>&1 && { echo "FAIL: a temporary of outdir left behind"; failed=1; }

# Tidy CSV: far-apart times, a rate below 1 Sps, an out-of-range value, a binary 2.
printf 'time_s,V1_V\n-9000000,1\n9000000,1\n' >far.csv
expect 2 "far.csv: line 3: time step 18000000 s .* is slower than 1 Sps" "$sim" trace info far.csv
printf 'time_s,V1_V\n0,1\n2.5088,1\n' >slow.csv
expect 2 "slow.csv: line 3: time step 2.5088 s \(0.4 Sps\) is slower than 1 Sps" "$sim" trace convert slow.csv x.rld
printf 'time_s,V1_V\n0,1\n0.00100352,99\n' >big.csv
expect 2 "big.csv: line 3: column 2 \(V1_V\): '99' is out of range: the column holds -21.47483648 to 21.47483647" \
  "$sim" trace convert big.csv x.rld
printf 'time_s,DI1,V1_V\n0,0,1\n0.00100352,5,1\n' >bin.csv
expect 2 "bin.csv: line 3: column 2 \(DI1\): '5' is not 0 or 1" "$sim" trace convert bin.csv x.rld
ls x.* >/dev/null 2>&1 && { echo "FAIL: a refused convert left $(ls x.*)"; failed=1; }

# .rld: V1's scale (byte 332 of synth's file: 56 + 48 comment + 8 x 28 + 4) set to INT32_MIN.
cp s.rld badscale.rld
printf '\000\000\000\200' | dd of=badscale.rld bs=1 seek=332 conv=notrunc 2>/dev/null
expect 2 "badscale.rld: byte 332: channel 8 'V1': scale -2147483648 is not one the format defines" \
  "$sim" trace info badscale.rld
expect 2 "badscale.rld: byte 332" "$sim" trace convert badscale.rld x.csv
# An input that cannot be read says why.
expect 2 "missing.rld: cannot open: No such file or directory" "$sim" trace info missing.rld
expect 2 "outdir: cannot open: it is a directory" "$sim" trace info outdir
# info of a good file prints no inf or nan.
"$sim" trace info s.rld >info.txt 2>&1 || { echo "FAIL: info s.rld"; failed=1; }
grep -Eiw "[-+]?(inf|nan)" info.txt && { echo "FAIL: info printed inf/nan"; failed=1; }

[ "$failed" -eq 0 ] && echo "trace errors ok"
exit "$failed"
