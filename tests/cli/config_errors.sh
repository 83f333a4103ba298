#!/bin/sh
# One bad configuration input, run as a user runs it: gap8sim must exit 2 with a message that names
# the file (and line) and the reason.
# usage: config_errors.sh GAP8SIM WORK_DIR CASE
set -u
bin=$1 work=$2 case=$3
rm -rf "$work" && mkdir -p "$work/dir.yaml"
cd "$work"
case $case in
  directory) set -- print-config --config dir.yaml; want='dir.yaml: cannot read: is a directory' ;;
  missing) set -- print-config --config nothere.yaml; want='nothere.yaml: cannot open: No such file or directory' ;;
  empty_name) set -- print-config --config ''; want='"": cannot open: No such file or directory' ;;
  endless) set -- print-config --config /dev/zero; want='/dev/zero: larger than 1024 KiB' ;;
  two_documents)
    printf 'fc:\n  core_id: 1\n---\nfc:\n  core_id: 2\n' > two.yaml
    set -- print-config --config two.yaml; want='two.yaml:3: a second YAML document starts here' ;;
  deep_flow)
    printf 'fc:\n  core_id: ' > deep.yaml
    awk 'BEGIN { for (i = 0; i < 10000; ++i) printf "["; print "" }' >> deep.yaml
    set -- print-config --config deep.yaml; want='deep.yaml:2: YAML nested too deeply' ;;
  deep_map)
    awk 'BEGIN { pad = ""; for (i = 0; i < 1000; ++i) { print pad "k:"; pad = pad " " } }' > deep.yaml
    set -- print-config --config deep.yaml; want='deep.yaml:[0-9]+: YAML nested too deeply' ;;
  icache_line) set -- print-config -p fc.icache.line_bytes=1024
    want='-p fc.icache.line_bytes: one set, fc.icache.ways x fc.icache.line_bytes = 4 x 1024 = 4096 bytes, does not fit in fc.icache.size_bytes = 1024' ;;
  l2_size) set -- print-config -p memory.l2.size_bytes=0x10000000
    want='-p memory.l2.size_bytes: 0x10000000 is out of range \[0x1000, 0x400000\]' ;;
  *) echo "unknown case $case" >&2; exit 1 ;;
esac
"$bin" "$@" > out.txt 2> err.txt
rc=$?
cat err.txt
if [ "$rc" -ne 2 ]; then echo "FAIL: exit $rc, expected 2" >&2; exit 1; fi
if ! grep -Eq -- "$want" err.txt; then echo "FAIL: stderr lacks: $want" >&2; exit 1; fi
if [ -s out.txt ]; then echo "FAIL: printed a configuration" >&2; exit 1; fi
echo "ok: exit 2 and the message"
