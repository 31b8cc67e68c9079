#!/usr/bin/env bash
# One chain of the cell study: run.sh ID [BUILD] (a row of runs.tsv). Runs (or resumes) the chain in
# data-samples/cell-study/ID with lammps-inputs/run-flow.sh at the long scale, each part turned into
# layer data at once (NGF_BIN); exit status as run-flow.sh's (0 done, 75 stopped: call again to resume).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
id=${1:?usage: run.sh ID [BUILD]} build=${2:-$root/build}
row=$(awk -F'\t' -v i="$id" '!/^#/ && $1 == i' "$here/runs.tsv")
[ -n "$row" ] || { echo "run.sh: no run '$id' in runs.tsv" >&2; exit 2; }
IFS=$'\t' read -r _ flow _ _ args <<<"$row"
read -r -a extra <<<"$args"
kappa=$(awk '{for (i = 1; i < NF; i++) if ($i == "kappa") print $(i + 1)}' <<<"$args")
if [ -n "$kappa" ]; then
  # the same physical time per stage at every stiffness: dt ~ 1/sqrt(kappa), so steps ~ sqrt(kappa),
  # from the long scale's base counts (scale-long.flows.tsv does the same for kappa 5e4 and 8e4)
  r=$(awk -v k="$kappa" 'BEGIN {print sqrt(k / 1e4)}')
  while read -r name steps; do
    extra+=(-var "$name" "$(awk -v s="$steps" -v r="$r" 'BEGIN {printf "%d", s * r + 0.5}')")
  done < <(awk '$1 == "variable" && $2 ~ /^(steps_(settle|press|steady_min|steady_max|steady_chute)|thermo_every|restart_every)$/ {print $2, $4}' \
             "$root/lammps-inputs/scale-long.lmp")
fi
mkdir -p "$root/data-samples/cell-study"
# a chain yields to building and testing: nice alone does not do it where each session is its own
# autogroup (a chain started with setsid competes with make test as an equal), so a chain that leads its
# own session lowers its autogroup too (never a shell's: that would slow the caller's other work)
if [ "$(ps -o sid= -p $$ | tr -d ' ')" = "$$" ] && [ -w /proc/self/autogroup ]; then echo 19 > /proc/self/autogroup 2> /dev/null || true; fi
NGF_BIN="$build/ngf-bin" exec "$root/lammps-inputs/run-flow.sh" "$flow" long "$root/data-samples/cell-study/$id" 1 "${extra[@]}"
