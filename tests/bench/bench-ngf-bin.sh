#!/usr/bin/env bash
# ngf-bin throughput (MB/s of decompressed text, particle-frames/s) beside `cat` and `zstd -dc`,
# on the bundled planar sample replicated to ~200 MB of text; 1 and 2 threads. Usage: bench-ngf-bin.sh BUILD_DIR
set -euo pipefail
build=$1
here=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
src=$here/data-samples/planar-V1/dump.planar-V1.txt.zst
meta=$here/data-samples/planar-V1/meta.planar-V1.txt
# 60 copies of the sample with shifted timesteps and no ITEM: TIME (the time then comes from dt_s)
zstd -dc "$src" > "$tmp/one.txt"
frames=$(grep -c '^ITEM: TIMESTEP' "$tmp/one.txt")
atoms=$(sed -n '/^ITEM: NUMBER OF ATOMS/{n;p;q}' "$tmp/one.txt")
for r in $(seq 0 59); do
  awk -v off=$((r * 1000000)) '
    skip { skip = 0; next }
    /^ITEM: TIME$/ { skip = 1; next }
    step { printf "%d\n", $1 + off; step = 0; next }
    /^ITEM: TIMESTEP$/ { step = 1 }
    { print }' "$tmp/one.txt"
done > "$tmp/big.txt"
zstd -q -3 "$tmp/big.txt" -o "$tmp/big.txt.zst"
bytes=$(stat -c %s "$tmp/big.txt")
pf=$((60 * frames * atoms))
t() { /usr/bin/time -f %e "$@" 2>&1 >/dev/null | tail -1; }
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
run3() { for i in 1 2 3; do t "$@"; done | median; }
c=$(run3 cat "$tmp/big.txt")
z=$(run3 zstd -dc "$tmp/big.txt.zst")
b1=$(run3 "$build/ngf-bin" -q -j 1 --meta "$meta" "$tmp/big.txt" -o "$tmp/o1.h5")
b2=$(run3 "$build/ngf-bin" -q -j 2 --meta "$meta" "$tmp/big.txt" -o "$tmp/o2.h5")
bz=$(run3 "$build/ngf-bin" -q -j 2 --meta "$meta" "$tmp/big.txt.zst" -o "$tmp/o3.h5")
mb() { awk -v b="$bytes" -v s="$1" 'BEGIN {printf "%.0f", b / 1e6 / s}'; }
printf "input: %d MB text, %d particle-frames (median of 3 runs, wall seconds)\n" "$((bytes / 1000000))" "$pf"
printf "%-28s %8s %8s\n" "reader" "MB/s" "ratio"
printf "%-28s %8s %8s\n" "cat" "$(mb "$c")" "1"
printf "%-28s %8s %8s\n" "ngf-bin text, 1 thread" "$(mb "$b1")" "$(awk -v a="$c" -v b="$b1" 'BEGIN {printf "%.2f", a/b}')"
printf "%-28s %8s %8s\n" "ngf-bin text, 2 threads" "$(mb "$b2")" "$(awk -v a="$c" -v b="$b2" 'BEGIN {printf "%.2f", a/b}')"
printf "%-28s %8s %8s\n" "zstd -dc" "$(mb "$z")" "1"
printf "%-28s %8s %8s\n" "ngf-bin .zst, 2 threads" "$(mb "$bz")" "$(awk -v a="$z" -v b="$bz" 'BEGIN {printf "%.2f", a/b}')"
printf "particle-frames/s, text 2 threads: %.3g\n" "$(awk -v p="$pf" -v s="$b2" 'BEGIN {print p / s}')"
