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
  # the same physical time per stage at every stiffness, from the long scale's base counts (ngf-study steps, core/material.hpp;
  # scale-long.flows.tsv does the same for kappa 5e4 and 8e4)
  mapfile -t scaled < <("$build/ngf-study" steps --kappa "$kappa" --scale "$root/lammps-inputs/scale-long.lmp" steps_settle steps_press steps_steady_min \
                          steps_steady_max steps_steady_chute thermo_every restart_every)
  for v in "${scaled[@]}"; do read -r -a w <<<"$v"; extra+=("${w[@]}"); done
fi
mkdir -p "$root/data-samples/cell-study"
# a chain yields to building and testing: nice alone does not do it where each session is its own
# autogroup (a chain started with setsid competes with make test as an equal), so a chain that leads its
# own session lowers its autogroup too (never a shell's: that would slow the caller's other work)
if [ "$(ps -o sid= -p $$ | tr -d ' ')" = "$$" ] && [ -w /proc/self/autogroup ]; then echo 19 > /proc/self/autogroup 2> /dev/null || true; fi
NGF_BIN="$build/ngf-bin" exec "$root/lammps-inputs/run-flow.sh" "$flow" long "$root/data-samples/cell-study/$id" 1 "${extra[@]}"
