#!/bin/bash
# `gap8sim run` reads --input and the weights once (sim/session/network_session.cpp), and opens them
# without blocking (kernels/ref/input_file.cpp): a pipe, /dev/stdin and a FIFO with a writer serve as the
# input, with the same report as the file (but for the "input" and "params" names); a FIFO with no writer
# is an error at once, not a wait. bash for <(...).
# usage: run_input_once.sh GAP8SIM DATA_DIR WORK_DIR CASE
set -u
sim=$1 data=$2 work=$3 case=$4
frame=$data/pulp-dronet/images-v2-himax-frames/frame_1.pgm weights=$data/pulp-dronet/dory-v3/pulp-dronet-v3
net=(--network resblock --gamma 0.125 --no-bypass --crop --json)
rm -rf "$work" && mkdir -p "$work" || exit 1
trap 'kill $(jobs -p) 2>/dev/null' EXIT # a writer left waiting on a FIFO
fail() { echo "FAIL: $*" >&2; exit 1; }
# The report without the names of the input and the parameters.
strip() { sed -e '/^  "input": /d' -e '/^  "params": /d' "$1"; }
same_as_file() { # the report in $1 is the file input's
  "$sim" run "${net[@]}" --input "$frame" > "$work/file.json" || fail "the file input failed"
  diff <(strip "$work/file.json") <(strip "$1") || fail "the report differs from the file input's"
  echo "ok: the same report as --input $frame"
}
case $case in
process_substitution)
  "$sim" run "${net[@]}" --input <(cat "$frame") > "$work/got.json" || fail "--input <(cat frame.pgm) failed"
  same_as_file "$work/got.json" ;;
dev_stdin_file)
  "$sim" run "${net[@]}" --input /dev/stdin < "$frame" > "$work/got.json" || fail "--input /dev/stdin < frame failed"
  same_as_file "$work/got.json" ;;
dev_stdin_pipe)
  cat "$frame" | "$sim" run "${net[@]}" --input /dev/stdin > "$work/got.json" || fail "cat frame | --input /dev/stdin failed"
  same_as_file "$work/got.json" ;;
fifo_writer)
  mkfifo "$work/frame.fifo" || exit 1
  cat "$frame" 2>/dev/null > "$work/frame.fifo" & # blocks in open until the run opens the FIFO
  timeout 60 "$sim" run "${net[@]}" --input "$work/frame.fifo" > "$work/got.json" || fail "a FIFO with a writer failed"
  wait
  same_as_file "$work/got.json" ;;
fifo_no_writer)
  mkfifo "$work/frame.fifo" || exit 1
  out=$(timeout 20 "$sim" run "${net[@]}" --input "$work/frame.fifo" 2>&1)
  rc=$?
  echo "$out"
  [ $rc = 124 ] && fail "the run waited for a writer (timeout)"
  [ $rc = 2 ] || fail "exit $rc, expected 2"
  grep -q 'frame.fifo: PGM header, byte 0: expected the magic number "P5" (binary PGM), found an empty file' \
    <<< "$out" || fail "no message naming the FIFO" ;;
weights_fifo)
  # The weights folder with one blob a FIFO: read twice, its second read would be empty.
  mkdir "$work/weights" && for f in "$(cd "$weights" && pwd)"/*; do ln -s "$f" "$work/weights/"; done
  rm "$work/weights/ConvBNRelu0_weights.hex" && mkfifo "$work/weights/ConvBNRelu0_weights.hex" || exit 1
  cat "$weights/ConvBNRelu0_weights.hex" 2>/dev/null > "$work/weights/ConvBNRelu0_weights.hex" &
  g1=(--network resblock --gamma 1.0 --bypass --json)
  timeout 120 "$sim" run "${g1[@]}" --weights "$work/weights" > "$work/got.json" || fail "a FIFO blob failed"
  wait
  "$sim" run "${g1[@]}" --weights "$weights" > "$work/file.json" || fail "the weights folder failed"
  diff <(strip "$work/file.json") <(strip "$work/got.json") || fail "the report differs from the folder's"
  echo "ok: the same report as --weights $weights" ;;
*) fail "unknown case $case" ;;
esac
