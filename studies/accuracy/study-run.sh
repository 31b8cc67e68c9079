#!/usr/bin/env bash
# One LAMMPS run of the accuracy study: study-run.sh ID OUTDIR (a row of runs.tsv). Writes OUTDIR/time.txt
# (wall and CPU seconds of lmp) beside the run's dump, metadata and log.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
id=$1 out=$2
row=$(awk -F'\t' -v i="$id" '!/^#/ && $1 == i' "$here/runs.tsv")
[ -n "$row" ] || { echo "study-run.sh: no run '$id' in runs.tsv" >&2; exit 2; }
IFS=$'\t' read -r _ flow series value args <<<"$row"
read -r -a extra <<<"$args"
if [[ $series == kappa* ]]; then
  # the same physical time per stage at every stiffness: dt ~ 1/sqrt(kappa), so steps ~ sqrt(kappa)
  r=$(awk -v k="$value" 'BEGIN {print sqrt(k / 1e4)}')
  while read -r name steps; do
    extra+=(-var "$name" "$(awk -v s="$steps" -v r="$r" 'BEGIN {printf "%d", s * r + 0.5}')")
  done < <(awk '$1 == "variable" && $2 ~ /^(steps_(settle|press|steady_min|steady_max|sample_min|sample_max|steady_chute|sample_chute)|thermo_every)$/ {print $2, $4}' \
             "$here/../../lammps-inputs/scale-small.lmp")
fi
rm -rf "$out.tmp"
mkdir -p "$out.tmp"
/usr/bin/time -f "%e s wall, %U s user, %S s sys" -o "$out.tmp/time.txt" \
  "$here/../../lammps-inputs/run-flow.sh" "$flow" small "$out.tmp" 1 "${extra[@]}"
rm -rf "$out" && mv "$out.tmp" "$out"
