#!/bin/sh
# gap8sim regress refuses to pass vacuously and names what is wrong (exit 2, before anything runs): a file
# that is not JSON, a baseline of another version or with a field missing, no runs, a run without layers, a
# --run that selects nothing, a run file that names an unknown network, a run file changed since the record,
# a --tolerance of an unknown metric (did you mean) or of one the baseline does not hold, two run files of
# one name.
# usage: regress_errors.sh GAP8SIM WORK_DIR
set -u
sim=$1 work=$2
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work" || exit 1
# expect STATUS REGEX ARGS...: gap8sim ARGS exits with STATUS and prints a line matching REGEX.
expect() {
  want=$1 regex=$2
  shift 2
  out=$("$sim" "$@" 2>&1); rc=$?
  echo "\$ gap8sim $*"
  echo "$out"
  [ "$rc" = "$want" ] || fail "exit $rc, expected $want"
  echo "$out" | grep -Eq -- "$regex" || fail "no line matches: $regex"
}
printf 'network: {block: resblock, gamma: 0.125, bypass: false}\n' > "$work/tiny.yaml"
sha=$(sha256sum "$work/tiny.yaml" | cut -d' ' -f1)
# baseline FILE RUNS: a version 1 baseline whose "runs" is RUNS.
baseline() {
  printf '{"format": "gap8sim regress baseline", "version": 1, "gap8sim": {"version": "0.1.0", "commit": "x"},\n "metrics": ["cluster_cycles", "fc_cycles"],\n "runs": %s}\n' "$2" > "$work/$1"
}
layer='{"frame": 1, "layer": "00_ConvBNRelu0", "cluster_cycles": 1, "fc_cycles": 1}'
baseline good.json "[{\"name\": \"tiny\", \"run_file\": \"tiny.yaml\", \"sha256\": \"$sha\", \"inputs\": [], \"network\": \"n\", \"layers\": [$layer]}]"

printf 'runs:\n  - tiny\n' > "$work/b.yaml"
expect 2 "b\.yaml: not JSON \(.*parse error" regress check "$work/b.yaml"
sed 's/"version": 1/"version": 2/' "$work/good.json" > "$work/v2.json"
expect 2 "v2\.json: version: 2: this gap8sim reads version 1 baselines" regress check "$work/v2.json"
sed 's/"sha256": "[0-9a-f]*", //' "$work/good.json" > "$work/nosha.json"
expect 2 "nosha\.json: runs\[0\]\.sha256: missing" regress check "$work/nosha.json"
sed 's/, "fc_cycles": 1}/}/' "$work/good.json" > "$work/nofc.json"
expect 2 "nofc\.json: runs\[0\]\.layers\[0\]\.fc_cycles: missing" regress check "$work/nofc.json"
baseline none.json '[]'
expect 2 "none\.json: runs: no runs: a check would compare nothing" regress check "$work/none.json"
baseline empty.json "[{\"name\": \"tiny\", \"run_file\": \"tiny.yaml\", \"sha256\": \"$sha\", \"inputs\": [], \"network\": \"n\", \"layers\": []}]"
expect 2 "empty\.json: runs\[0\]\.layers: no layers" regress check "$work/empty.json"
expect 2 "--run tin: no run of .*good\.json is called so \(did you mean tiny\?" regress check "$work/good.json" --run tin
expect 2 "unknown metric 'energy' \(did you mean energy_uJ\?" regress check "$work/good.json" --tolerance energy=1
expect 2 "--tolerance energy_uJ=1: .*good\.json does not hold energy_uJ" regress check "$work/good.json" --tolerance energy_uJ=1
expect 2 "--tolerance cluster_cycles=1O: the tolerance is a percentage" regress check "$work/good.json" --tolerance cluster_cycles=1O
printf 'network: {block: nonsense, gamma: 0.125}\n' > "$work/nonsense.yaml"
expect 2 "nonsense\.yaml:1: network\.block" regress record "$work/nonsense.yaml" -o "$work/n.json"
[ -e "$work/n.json" ] && fail "record wrote a baseline for an unknown network"
mkdir -p "$work/other" && cp "$work/tiny.yaml" "$work/other/tiny.yaml"
expect 2 "both runs would be named tiny" regress record "$work/tiny.yaml" "$work/other/tiny.yaml" -o "$work/n.json"
expect 2 "no run file" regress record -o "$work/n.json"
expect 2 "unknown subcommand 'chek' \(did you mean check\?" regress chek "$work/good.json"
printf '# edited\n' >> "$work/tiny.yaml"
expect 2 "good\.json: run tiny: the run file tiny\.yaml changed since the baseline was recorded \(SHA-256 $sha, now" \
  regress check "$work/good.json"
rm "$work/tiny.yaml"
expect 2 "good\.json: run tiny: its run file .*tiny\.yaml cannot be read" regress check "$work/good.json"
echo "ok"
