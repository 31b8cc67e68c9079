#!/usr/bin/env bash
# The ngf-bin gate (issue 28): ngf-bin against the parse floor (ngf_bench_parse_floor: the bare read +
# number-parse loop), measured in the same run, interleaved (floor, -j 1, -j 2, floor, ...), on two dump
# shapes made from the bundled planar-V1 sample by repeating its frames: our deck's (LAMMPS's %g
# numbers) and the same 16 columns with 17-digit mantissas (what a foreign deck's dump_modify format
# writes). A slow spell of the machine hits all three runs of a round, so the gate compares per-round
# ratios (median over the rounds), never absolute times. Fails (exit 1) when, on either shape,
#   - ngf-bin -j 1's CPU time (user + system) over the floor's rises above MAX_FLOOR_RATIO_<shape>,
#   - two threads give less than MIN_SPEEDUP times one thread,
#   - the peak RSS of any run exceeds MAX_RSS_MB (the dumps are larger than that, so memory that
#     grows with the file, a mapped file's pages among it, fails).
# Usage: bench-gate.sh BUILD_DIR [WORKDIR] [ROUNDS]; the dumps are cached in WORKDIR. With RSS_ONLY=1,
# one round of ngf-bin and the RSS bound only: what ctest runs (bench-gate-rss), robust on a busy machine.
set -euo pipefail
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")/../.." && pwd)
work=${2:-$here/results/bench-gate}
rounds=${3:-9}
# Stated bounds. The CPU ratio to the floor measured when the gate was made: 1.59 (ours) and 1.58 (long
# mantissas), medians of 9 rounds whose single values spread from 1.38 to 2.21; 1.2x that is the bound,
# so a regression of a fifth fails and the machine's noise does not. The speedup is issue 28's. The RSS
# bound is the issue's; ngf-bin needs ~42 MB (a mapped file's pages made it 217 and 392 MB here).
MAX_FLOOR_RATIO_ours=${MAX_FLOOR_RATIO_ours:-1.9}
MAX_FLOOR_RATIO_long=${MAX_FLOOR_RATIO_long:-1.9}
MIN_SPEEDUP=${MIN_SPEEDUP:-1.7}
MAX_RSS_MB=${MAX_RSS_MB:-64}
sample=$here/data-samples/planar-V1
meta=$sample/meta.planar-V1.txt
mkdir -p "$work"
# shape REPEATS FORMAT: the sample's frames REPEATS times over (timesteps kept increasing), every number
# of the atom rows rewritten with FORMAT ("" leaves them as LAMMPS wrote them)
make_dump() {
  local out=$1 repeats=$2 fmt=$3
  [ -s "$out" ] && return 0
  echo "bench-gate: writing $out" >&2
  zstd -dcq "$sample/dump.planar-V1.txt.zst" | awk -v r="$repeats" -v fmt="$fmt" '
    {lines[++nl] = $0; if (prev ~ /^ITEM: TIMESTEP/) last = $0 + 0; prev = $0}
    END {
      for (rep = 0; rep < r; rep++) {
        body = 0; ts = 0
        for (j = 1; j <= nl; j++) {
          line = lines[j]
          if (line ~ /^ITEM: TIMESTEP/) {print line; ts = 1; body = 0; continue}
          if (ts) {printf "%d\n", line + rep * (last + 1000); ts = 0; continue}
          if (line ~ /^ITEM: ATOMS/) {print line; body = 1; continue}
          if (line ~ /^ITEM:/) {body = 0; print line; continue}
          if (body && fmt != "") {
            nf = split(line, f, " "); out = f[1] " " f[2]
            for (c = 3; c <= nf; c++) out = out " " sprintf(fmt, f[c] * (1 + 1e-16 * c))
            print out
          } else print line
        }
      }
    }' > "$out.tmp"
  mv "$out.tmp" "$out"
}
make_dump "$work/ours.txt" 40 ""
make_dump "$work/long.txt" 40 "%.17g"
if [ "${RSS_ONLY:-0}" = 1 ]; then
  fail=0
  for shape in ours long; do
    /usr/bin/time -f %M -o "$work/time.out" "$build/ngf-bin" -q -j 2 --meta "$meta" "$work/$shape.txt" -o "$work/out.h5"
    rss=$(awk '{printf "%.1f", $1 / 1024}' "$work/time.out")
    echo "$shape.txt ($(($(stat -c %s "$work/$shape.txt") / 1000000)) MB): peak RSS $rss MB (bound $MAX_RSS_MB)"
    awk -v r="$rss" -v m="$MAX_RSS_MB" 'BEGIN {exit !(r > m)}' && fail=1
  done
  rm -f "$work/ours.txt" "$work/long.txt" "$work/out.h5"  # 600 MB, made again in ~20 s
  exit $fail
fi

# one run: a line "round shape what wall_s cpu_s rss_kib" in the log (CPU = user + system); a run that
# fails stops the gate
run() {
  local r=$1 shape=$2 what=$3
  shift 3
  /usr/bin/time -f "%e %U %S %M" -o "$work/time.out" "$@" > /dev/null 2> "$work/stderr.out" ||
    { echo "bench-gate: failed: $* ($(head -c 300 "$work/stderr.out"))" >&2; exit 2; }
  awk -v r="$r" -v s="$shape" -v w="$what" '{printf "%s\t%s\t%s\t%s\t%.3f\t%s\n", r, s, w, $1, $2 + $3, $4}' "$work/time.out" >> "$log"
}
floor=${FLOOR:-$build/tests/bench/ngf_bench_parse_floor}  # FLOOR: another build's, to gate an old ngf-bin
log=$work/gate.tsv
: > "$log"
for r in $(seq "$rounds"); do
  for shape in ours long; do
    in=$work/$shape.txt
    run "$r" "$shape" floor "$floor" "$in"
    for j in 1 2; do run "$r" "$shape" "j$j" "$build/ngf-bin" -q -j "$j" --meta "$meta" "$in" -o "$work/out.h5"; done
  done
done
fail=0
printf "| dump | MB | floor s | -j 1 s | -j 2 s | -j 1 / floor, CPU | -j 1 / -j 2, wall | peak RSS MB | verdict |\n|---|---|---|---|---|---|---|---|---|\n"
for shape in ours long; do
  bound_var=MAX_FLOOR_RATIO_$shape
  line=$(awk -F'\t' -v s="$shape" -v mb="$(stat -c %s "$work/$shape.txt")" -v maxr="${!bound_var}" \
             -v mins="$MIN_SPEEDUP" -v maxm="$MAX_RSS_MB" '
    function med(a, n,   i, j, t) {
      for (i = 2; i <= n; i++) {t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t}
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    $2 == s {w[$1, $3] = $4; cpu[$1, $3] = $5; if ($3 != "floor" && $6 / 1024 > rss) rss = $6 / 1024
             if (!($1 in seen)) {seen[$1]; nr++; rs[nr] = $1}}
    END {
      for (q = 1; q <= nr; q++) {
        r = rs[q]; fl[q] = w[r, "floor"]; a1[q] = w[r, "j1"]; a2[q] = w[r, "j2"]
        ratio[q] = cpu[r, "j1"] / cpu[r, "floor"]; sp[q] = w[r, "j1"] / w[r, "j2"]
      }
      mr = med(ratio, nr); ms = med(sp, nr)
      v = (mr <= maxr && ms >= mins && rss <= maxm) ? "pass" : "FAIL"
      printf "| %s | %.0f | %.3f | %.3f | %.3f | %.2f (bound %.2f) | %.2fx (bound %.2f) | %.1f (bound %d) | %s |\n",
        s, mb / 1e6, med(fl, nr), med(a1, nr), med(a2, nr), mr, maxr, ms, mins, rss, maxm, v
    }' "$log")
  echo "$line"
  case $line in *FAIL*) fail=1 ;; esac
done
echo
echo "medians of $rounds interleaved rounds (of the per-round ratios); times are wall s; runs in $log"
exit $fail
