#!/usr/bin/env bash
# ngf-bin throughput on one LAMMPS run's frames as text, .gz, .zst and LAMMPS binary, with 1 and 2
# threads, beside the floors (cat, zstd -dc, gzip -dc, a bare fast_float loop over every number) and
# the baselines a user might otherwise use (numpy, MDAnalysis). Median of 3 runs, wall seconds.
# The frames: the bench scale's planar-V1 run (1926 grains) writing 1000 frames, as text (LAMMPS's
# custom/zstd, decompressed, ITEM: TIME removed: MDAnalysis cannot read it) and, from the same run,
# as a LAMMPS binary dump; cached in WORKDIR. Usage: bench-ngf-bin.sh BUILD_DIR [WORKDIR]
set -euo pipefail
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")/../.." && pwd)
work=${2:-$here/results/bench-ngf-bin}
mkdir -p "$work"
run=$work/lammps
if [ ! -s "$run/dump.planar-V1.bin" ]; then
  echo "bench-ngf-bin: writing 1000 frames with lmp (~1 min)" >&2
  rm -rf "$run"
  "$here/lammps-inputs/run-flow.sh" planar-V1 bench "$run" 1 -var frames 1000 -var bench_binary 1 > /dev/null
fi
meta=$run/meta.planar-V1.txt
txt=$work/dump.txt
if [ ! -s "$txt.gz" ]; then
  zstd -dcq "$run/dump.planar-V1.txt.zst" | awk 'skip {skip = 0; next} /^ITEM: TIME$/ {skip = 1; next} {print}' > "$txt"
  zstd -q -3 -f "$txt" -o "$txt.zst"
  gzip -6 -c "$txt" > "$txt.gz"
fi
bin=$run/dump.planar-V1.bin
bytes=$(stat -c %s "$txt")
frames=$(grep -c '^ITEM: TIMESTEP' "$txt")
atoms=$(sed -n '/^ITEM: NUMBER OF ATOMS/{n;p;q}' "$txt")
pf=$((frames * atoms))
layers=80

t() { /usr/bin/time -f %e "$@" 2>&1 >/dev/null | tail -1; }
median() { sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
run3() { for i in 1 2 3; do t "$@"; done | median; }
row() {  # row NAME INPUT_BYTES SECONDS REFERENCE_NAME REFERENCE_SECONDS
  awk -v n="$1" -v b="$2" -v s="$3" -v rn="$4" -v rs="$5" -v pf="$pf" -v tb="$bytes" 'BEGIN {
    if (s == "NA" || rs == "NA") {printf "| %s | NA | NA | NA | not installed |\n", n; exit}
    r = rn == "-" ? "—" : sprintf("%.2f of %s", rs / s, rn)
    printf "| %s | %.0f | %.0f | %.3g | %s |\n", n, b / 1e6 / s, tb / 1e6 / s, pf / s, r}'
}
ngf=("$build/ngf-bin" -q --meta "$meta" -o "$work/out.h5")

c_txt=$(run3 cat "$txt")
c_bin=$(run3 cat "$bin")
z=$(run3 zstd -dcq "$txt.zst")
g=$(run3 gzip -dc "$txt.gz")
floor=$(run3 "$build/tests/bench/ngf_bench_parse_floor" "$txt")
declare -A b
for fmt in txt gz zst bin; do
  case $fmt in txt) in=$txt ;; gz) in=$txt.gz ;; zst) in=$txt.zst ;; bin) in=$bin ;; esac
  for j in 1 2; do b[$fmt$j]=$(run3 "${ngf[@]}" -j "$j" "$in"); done
done
np=NA mda=NA
if /usr/bin/python3 -c 'import numpy' 2>/dev/null; then np=$(run3 /usr/bin/python3 "$here/tests/bench/baseline_numpy.py" "$txt" "$layers"); fi
if /usr/bin/python3 -c 'import MDAnalysis' 2>/dev/null; then mda=$(run3 /usr/bin/python3 "$here/tests/bench/baseline_mdanalysis.py" "$txt" "$layers"); fi

echo "frames: $frames of $atoms grains ($pf particle-frames), 16 columns; text $((bytes / 1000000)) MB," \
  "gz $(($(stat -c %s "$txt.gz") / 1000000)) MB, zst $(($(stat -c %s "$txt.zst") / 1000000)) MB, binary $(($(stat -c %s "$bin") / 1000000)) MB"
echo "median of 3 runs; MB/s of the input file and of the equivalent text; ratio = reference time / ours"
echo
echo "| reader | input MB/s | text-equivalent MB/s | particle-frames/s | ours against the reference |"
echo "|---|---|---|---|---|"
row "cat, text" "$bytes" "$c_txt" - -
row "bare fast_float loop over every number (1 thread)" "$bytes" "$floor" - -
row "numpy reader + slab bincount (python3-numpy)" "$bytes" "$np" - -
row "MDAnalysis LAMMPSDUMP reader + bincount" "$bytes" "$mda" - -
row "ngf-bin text, 1 thread" "$bytes" "${b[txt1]}" "the bare loop" "$floor"
row "ngf-bin text, 2 threads" "$bytes" "${b[txt2]}" "the bare loop" "$floor"
row "ngf-bin text, 2 threads" "$bytes" "${b[txt2]}" "numpy" "$np"
row "ngf-bin text, 2 threads" "$bytes" "${b[txt2]}" "MDAnalysis" "$mda"
row "gzip -dc" "$(stat -c %s "$txt.gz")" "$g" - -
row "ngf-bin .gz, 1 thread" "$(stat -c %s "$txt.gz")" "${b[gz1]}" "gzip -dc" "$g"
row "ngf-bin .gz, 2 threads" "$(stat -c %s "$txt.gz")" "${b[gz2]}" "gzip -dc" "$g"
row "zstd -dc" "$(stat -c %s "$txt.zst")" "$z" - -
row "ngf-bin .zst, 1 thread" "$(stat -c %s "$txt.zst")" "${b[zst1]}" "zstd -dc" "$z"
row "ngf-bin .zst, 2 threads" "$(stat -c %s "$txt.zst")" "${b[zst2]}" "zstd -dc" "$z"
row "cat, binary" "$(stat -c %s "$bin")" "$c_bin" - -
row "ngf-bin binary, 1 thread" "$(stat -c %s "$bin")" "${b[bin1]}" "ngf-bin text 1 thread" "${b[txt1]}"
row "ngf-bin binary, 2 threads" "$(stat -c %s "$bin")" "${b[bin2]}" "ngf-bin text 2 threads" "${b[txt2]}"
