#!/usr/bin/env bash
# What a second thread gives ngf-bin (issue 16): wall time with -j 1 and -j 2 on the same text and
# .zst dumps, runs interleaved (1, 2, 1, 2, ...) so that a slow spell of the machine hits both, median
# of N; beside them the two-core limit for .zst, 1/(1/zstd_rate + 1/parse_rate), from `zstd -dc` and
# ngf-bin -j 1 on the plain text, measured in the same loop. Uses the dumps of bench-ngf-bin.sh
# (WORKDIR/dump.txt, dump.txt.zst, lammps/meta.planar-V1.txt: run it first).
#   tests/bench/bench-threads.sh BUILD_DIR [WORKDIR] [N]
set -euo pipefail
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")/../.." && pwd)
work=${2:-$here/results/bench-ngf-bin}
n=${3:-9}
txt=$work/dump.txt meta=$work/lammps/meta.planar-V1.txt
[ -s "$txt" ] && [ -s "$txt.zst" ] || { echo "bench-threads: no $txt(.zst): run tests/bench/bench-ngf-bin.sh first" >&2; exit 1; }
t() { /usr/bin/time -f %e "$@" 2>&1 >/dev/null | tail -1; }
ngf=("$build/ngf-bin" -q --meta "$meta" -o "$work/threads.h5")
log=$work/threads.tsv
: > "$log"
for i in $(seq "$n"); do
  for j in 1 2; do
    echo -e "text\t$j\t$(t "${ngf[@]}" -j "$j" "$txt")" >> "$log"
    echo -e "zst\t$j\t$(t "${ngf[@]}" -j "$j" "$txt.zst")" >> "$log"
  done
  echo -e "zstd-dc\t1\t$(t zstd -dcq "$txt.zst")" >> "$log"
done
med() { awk -F'\t' -v k="$1" -v j="$2" '$1 == k && $2 == j {print $3}' "$log" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
t1=$(med text 1) t2=$(med text 2) z1=$(med zst 1) z2=$(med zst 2) zd=$(med zstd-dc 1)
bytes=$(stat -c %s "$txt")
awk -v b="$bytes" -v t1="$t1" -v t2="$t2" -v z1="$z1" -v z2="$z2" -v zd="$zd" -v n="$n" 'BEGIN {
  mb = b / 1e6
  printf "median of %d interleaved runs, wall s; MB/s of the equivalent text (%.0f MB)\n\n", n, mb
  printf "| input | 1 thread | 2 threads | 2 threads / 1 thread |\n|---|---|---|---|\n"
  printf "| text | %.3f s (%.0f MB/s) | %.3f s (%.0f MB/s) | %.2fx |\n", t1, mb / t1, t2, mb / t2, t1 / t2
  printf "| .zst | %.3f s (%.0f MB/s) | %.3f s (%.0f MB/s) | %.2fx |\n", z1, mb / z1, z2, mb / z2, z1 / z2
  lim = 1 / (zd / mb + t1 / mb)
  printf "\n.zst on 2 threads: %.0f MB/s = %.2f of the two-core limit 1/(1/zstd_rate + 1/parse_rate) = %.0f MB/s (zstd -dc %.0f MB/s, ngf-bin -j 1 on text %.0f MB/s)\n", mb / z2, mb / z2 / lim, lim, mb / zd, mb / t1
}'
