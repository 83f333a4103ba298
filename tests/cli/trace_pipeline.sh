#!/bin/sh
# The gap8sim trace commands end to end: synth -> info -> convert (tidy CSV, back to .rld, logger CSV) -> plot.
# Usage: trace_pipeline.sh GAP8SIM WORKDIR
set -eu
sim=$1
dir=$2
mkdir -p "$dir"
cd "$dir"
rm -f synth.rld synth.csv back.rld logger.csv plot.svg

"$sim" trace synth synth.rld --layers conv1,dw2,fc3 >/dev/null
info=$("$sim" trace info synth.rld)
echo "$info" | grep -q "file version 4" || { echo "info: not v4"; exit 1; }
echo "$info" | grep -q "layer dw2" || { echo "info: layer dw2 missing"; exit 1; }

"$sim" trace convert synth.rld synth.csv >/dev/null
head -1 synth.csv | grep -q "^time_s,.*fc_power_mW,.*,layer$" || { echo "tidy CSV header wrong"; exit 1; }
"$sim" trace convert synth.csv back.rld >/dev/null
"$sim" trace info back.rld | grep -q "3 x 1000 samples" || { echo "round trip lost samples"; exit 1; }
"$sim" trace convert synth.rld logger.csv --to logger-csv >/dev/null
test -s logger.csv || { echo "logger CSV empty"; exit 1; }

"$sim" trace plot synth.rld -o plot.svg
grep -q "<svg" plot.svg && grep -q "conv1" plot.svg || { echo "plot lacks the svg root or a layer label"; exit 1; }

# A file that is not what it claims to be is an error (exit 2), never a crash.
printf 'hello' > not.rld
set +e
"$sim" trace info not.rld 2>err.txt
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "bad file: exit $rc, expected 2"; exit 1; }
grep -q "bad magic\|truncated" err.txt || { echo "bad file: message: $(cat err.txt)"; exit 1; }
echo "trace pipeline ok"
