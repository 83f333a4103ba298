#!/bin/sh
# The HyperRAM takes host memory only where it is touched: hello.elf never uses L3, so its peak RSS with a
# 64 MiB HyperRAM (the largest periph.hyperram.size_bytes) is within 2 MiB of that with a 4 KiB one. Zeroed
# up front, the 64 MiB would add 64 MiB; the margin covers allocator noise (a few hundred KiB).
# usage: hyperram_rss.sh GAP8SIM HELLO.elf   (exit 77, skipped, without GNU time)
set -u
bin=$1 elf=$2
[ -x /usr/bin/time ] && /usr/bin/time -f %M true > /dev/null 2>&1 || { echo "skip: no GNU time"; exit 77; }
rss=$(mktemp) || exit 1
trap 'rm -f "$rss"' EXIT
peak_kib() { /usr/bin/time -f %M -o "$rss" "$bin" exec "$elf" -p periph.hyperram.size_bytes="$1" > /dev/null 2>&1 && tail -n 1 "$rss"; }
small=$(peak_kib 0x1000) && large=$(peak_kib 0x4000000) || { echo "FAIL: the runs failed" >&2; exit 1; }
echo "peak RSS: ${small} KiB with 4 KiB of HyperRAM, ${large} KiB with 64 MiB"
if [ $((large - small)) -gt 2048 ]; then
  echo "FAIL: the HyperRAM adds $((large - small)) KiB (more than 2 MiB) to a program that never uses it" >&2
  exit 1
fi
echo "ok"
