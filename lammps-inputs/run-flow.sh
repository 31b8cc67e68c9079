#!/usr/bin/env bash
# Runs one flow of flows.tsv: run-flow.sh FLOW SCALE OUTDIR [NP [extra lmp arguments, e.g. -var bench_stress 1]]
set -euo pipefail
flow=$1 scale=$2 out=$3 np=${4:-1}
shift $(( $# < 4 ? $# : 4 ))
here=$(cd "$(dirname "$0")" && pwd)
row=$(awk -F'\t' -v f="$flow" '!/^#/ && $1 == f' "$here/flows.tsv")
[ -n "$row" ] || { echo "run-flow.sh: no flow '$flow' in flows.tsv" >&2; exit 2; }
IFS=$'\t' read -r name family vf pf gf theta topbc <<<"$row"
extra=()
if [[ $pf == from:* ]]; then
  src=${pf#from:}
  log="$(dirname "$out")/$src/log.lammps"
  [ -f "$log" ] || { echo "run-flow.sh: $flow needs $src first (no $log)" >&2; exit 2; }
  # mean top-wall pressure over the sampled stage of the source run
  p=$(awk '/^MEAN_TOP_WALL_PRESSURE/ {print $2}' "$log" | tail -1)
  [ -n "$p" ] || { echo "run-flow.sh: no MEAN_TOP_WALL_PRESSURE in $log" >&2; exit 2; }
  extra=(-var Pwall_abs "$p")
  pf=1
fi
mkdir -p "$out"
lmp_cmd=(lmp)
[ "$np" -gt 1 ] && lmp_cmd=(mpirun --allow-run-as-root -np "$np" lmp)
# the run reads its own copy of the deck: LAMMPS reads input files as it goes, so editing the decks
# during a run would change it midway; the copy also records what made the data
mkdir -p "$out/deck"
cp "$here/in.flow" "$here/material.lmp" "$here/fixed-volume.lmp" "$here/scale-$scale.lmp" "$out/deck/"
cd "$out"
"${lmp_cmd[@]}" -in deck/in.flow -log log.lammps -screen none -var deckdir deck -var outdir . \
  -var flow "$name" -var family "$family" -var Vf "$vf" -var Pf "$pf" -var Gf "$gf" -var theta "$theta" \
  -var topbc "$topbc" -var scale "$scale" "${extra[@]}" "$@"
