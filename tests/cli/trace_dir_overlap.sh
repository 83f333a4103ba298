#!/bin/sh
# Two `gap8sim run --trace-dir D` at once, at 64 and 32 kSps: the later to take the folder is refused (exit 2,
# a message that says why, no report), and D ends with one run's whole set: every file reads back at the
# report's rate.
# usage: trace_dir_overlap.sh GAP8SIM WORK_DIR CASES [FRAMES]
# KEEP_GOING=1: run every case and count the failures instead of stopping at the first.
set -u
sim=$1 work=$2 cases=$3 frames=${4:-5}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
rand() { od -An -N2 -tu2 /dev/urandom | tr -d ' '; }
bad() { echo "FAIL (case $i, status $ra and $rb): $*"; return 1; }
run() { "$sim" run --network resblock --gamma 0.125 --no-bypass --frames "$frames" --trace-dir D --json --sample-rate "$@"; }

one_case() {
    rm -rf D
    run 64000 >a.json 2>a.err &
    a=$!
    sleep "0.$(printf %03d $(($(rand) % 400)))"
    run 32000 >b.json 2>b.err
    rb=$?
    wait $a
    ra=$?
    for r in "$ra:a" "$rb:b"; do
        rc=${r%%:*} who=${r##*:}
        case $rc in
        0) ;;
        2)
            grep -q "another gap8sim run is writing to this folder" $who.err || { bad "$who refused: $(cat $who.err)"; return 1; }
            [ ! -s $who.json ] || { bad "the refused run $who printed a report"; return 1; }
            ;;
        *) bad "run $who: $(tail -1 $who.err)"; return 1 ;;
        esac
    done
    [ "$ra" = 0 ] || [ "$rb" = 0 ] || { bad "both runs refused"; return 1; }
    rate=$(sed -n 's/^    "sample_rate_Sps": \([0-9]*\),*$/\1/p' D/report.json)
    [ -n "$rate" ] || { bad "no sample rate in report.json"; return 1; }
    for f in power.rld power_tidy.csv; do
        "$sim" trace info "D/$f" >info.txt 2>&1 || { bad "$f does not read back: $(tail -1 info.txt)"; return 1; }
        grep -q "sample rate *$rate Sps" info.txt || { bad "$f is not at the report's $rate Sps"; return 1; }
    done
    # The logger's CSV (gap8sim writes it, does not read it): its header's rate.
    grep -q "^Sample Rate,$rate\$" D/power.csv || { bad "power.csv is not at the report's $rate Sps"; return 1; }
    [ -z "$(ls -A D | grep 'partial\|staged')" ] || { bad "a temporary left in D"; return 1; }
    if [ "$ra" = 2 ] || [ "$rb" = 2 ]; then refused=$((refused + 1)); else both=$((both + 1)); fi
    return 0
}

refused=0 both=0 failed=0 i=0
while [ $i -lt "$cases" ]; do
    i=$((i + 1))
    if ! one_case; then
        failed=$((failed + 1))
        [ "${KEEP_GOING:-0}" = 1 ] || { ls -la D; exit 1; }
    fi
done
echo "$cases overlaps: one run refused $refused, both ran one after the other $both, failed $failed; D one run's whole set"
[ "$failed" = 0 ]
