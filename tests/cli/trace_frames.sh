#!/bin/sh
# A run of three frames whose frame pad falls and rises inside one sample window (DI2 stays high from the
# first frame to the last): trace info and trace plot still name every frame's layers as the run's own
# power.svg does (no L<n>), and trace info counts three frames.
# Usage: trace_frames.sh GAP8SIM WORKDIR
set -eu
sim=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$sim" run --network resblock --gamma 0.125 --no-bypass --frames 3 --trace-dir f3 -q > /dev/null || fail "run"
"$sim" trace info f3/power.rld --json > info.json || fail "trace info"
python3 - <<'PY' || fail "trace info's layers and frames"
import json
j = json.load(open("info.json"))
names = ["first_conv", "pool", "B1.conv1", "B1.conv2", "B2.conv1", "B2.conv2", "B3.conv1", "B3.conv2", "fc"]
got = [(m["name"], m["frame"]) for m in j["markers"]]
want = [(n, f) for f in range(3) for n in names]
assert got == want, got
assert len(j["frames"]) == 3, j["frames"]
PY
"$sim" trace plot f3/power.rld -o plot.svg || fail "trace plot"
plot=$(grep -o 'data-name="[^"]*"' plot.svg | sort | uniq -c | tr -s ' ')
run=$(grep -o 'data-name="[^"]*"' f3/power.svg | sort | uniq -c | tr -s ' ')
[ "$plot" = "$run" ] || fail "trace plot's layers differ from power.svg's: $plot vs $run"
grep -q 'data-name="L[0-9]' plot.svg && fail "trace plot names an extra layer L<n>"
echo "ok: 27 layers in 3 frames, trace plot labels them as power.svg does"
