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
  # the same physical time per stage at every stiffness (ngf-study steps, core/material.hpp; BUILD: the tools)
  mapfile -t scaled < <("${BUILD:-$here/../../build}/ngf-study" steps --kappa "$value" --scale "$here/../../lammps-inputs/scale-small.lmp" steps_settle steps_press steps_steady_min \
                          steps_steady_max steps_sample_min steps_sample_max steps_steady_chute steps_sample_chute thermo_every)
  for v in "${scaled[@]}"; do read -r -a w <<<"$v"; extra+=("${w[@]}"); done
fi
rm -rf "$out.tmp"
mkdir -p "$out.tmp"
/usr/bin/time -f "%e s wall, %U s user, %S s sys" -o "$out.tmp/time.txt" \
  "$here/../../lammps-inputs/run-flow.sh" "$flow" small "$out.tmp" 1 "${extra[@]}"
rm -rf "$out" && mv "$out.tmp" "$out"
