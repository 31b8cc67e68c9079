#!/usr/bin/env bash
# One chain of the annulus study: run.sh ID [BUILD] (a row of runs.tsv). Runs (or resumes) the chain in
# data-samples/annulus/ID with lammps-inputs/run-annulus.sh under the plan below, each sampled part turned
# into layer data at once; exit status as run-annulus.sh's (0 done, 75 stopped: call again to resume).
# The plan, the same for every speed: 15 d of the inner face's travel to approach steady flow, 25 d sampled
# in parts of 5 d (20 frames each); the steps from ngf-study steps --plan (run-annulus.sh), the cost in
# studies/annulus/README.md.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
id=${1:?usage: run.sh ID [BUILD]} build=${2:-$root/build}
row=$(awk -F'\t' -v i="$id" '!/^#/ && $1 == i' "$here/runs.tsv")
[ -n "$row" ] || { echo "run.sh: no run '$id' in runs.tsv" >&2; exit 2; }
IFS=$'\t' read -r _ vi args <<<"$row"
read -r -a extra <<<"$args"
mkdir -p "$root/data-samples/annulus"
# a chain that leads its own session yields to building and testing (studies/cell/run.sh says why)
if [ "$(ps -o sid= -p $$ | tr -d ' ')" = "$$" ] && [ -w /proc/self/autogroup ]; then echo 19 > /proc/self/autogroup 2> /dev/null || true; fi
APPROACH_TRAVEL_D=15 GOAL_TRAVEL_D=25 PART_TRAVEL_D=5 PART_FRAMES=20 NGF_BIN="$build/ngf-bin" exec "$root/lammps-inputs/run-annulus.sh" "$vi" "$root/data-samples/annulus/$id" "${extra[@]}"
