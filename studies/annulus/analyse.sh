#!/usr/bin/env bash
# The annulus study's profiles and comparison (issue 45), from the committed layer data of its chains
# (data-samples/annulus/ID/parts):
#   studies/annulus/analyse.sh BUILD PARAMS HEADLINE OUT   (make annulus-study: the demo's fit and headline)
# This script runs the tools and names files; it computes nothing. Per run of runs.tsv with sampled parts:
# its profile, bundled as data-samples/annulus/ID.profile.tsv (ngf-average --check-equilibrium over the parts
# so far, no strain rule: the creeping tail never reaches a strain of 25, and it is what is measured; the wall
# exclusion 3 d, the smallest that passes the radial balance in every run: at 2 d the 0.03 V0 run's
# d sigma_rr/dr = -(sigma_rr - sigma_tt)/r misses by up to 19.2 % (its 5 parts) in the shells 2-3 d from a wall, where the grains
# layer; and 4 d, the planar families', as the analysis choice's spread in OUT/exclusion-4d); a run
# still sampling is marked interim in its profile's name in the report (its metadata say how many parts).
# Then ngf-annulus on the bundled profiles, with each run's torque files (LAMMPS's torque on each cylinder against
# the stress's): OUT/annulus.tsv, shells.tsv, README.md, figures in OUT/figures.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
usage="usage: analyse.sh BUILD PARAMS HEADLINE OUT"
build=$(cd "${1:?$usage}" && pwd) params=${2:?$usage} headline=${3:?$usage} out=${4:?$usage}
# (ANNULUS_RUNS, ANNULUS_DATA, ANNULUS_BUNDLE name other runs, chains and a directory for the profiles; its test does)
runs=${ANNULUS_RUNS:-$here/runs.tsv} data=${ANNULUS_DATA:-$root/data-samples/annulus} bundle=${ANNULUS_BUNDLE:-$root/data-samples/annulus}
mkdir -p "$out/exclusion-4d" "$bundle"
profiles=() wide=() torques=()
while IFS=$'\t' read -r id _ _; do
  case $id in ''|'#'*) continue ;; esac
  ls "$data/$id"/parts/part-*.bins.h5 > /dev/null 2>&1 || { echo "analyse.sh: $id: no sampled parts yet" >&2; continue; }
  state=done; [ -f "$data/$id/.done" ] || state=interim
  "$build/ngf-average" -q --min-strain 0 --wall-exclusion 3 --check-equilibrium "$data/$id"/parts/part-*.bins.h5 -o "$bundle/$id.profile.tsv"
  "$build/ngf-average" -q --min-strain 0 --wall-exclusion 4 --check-equilibrium "$data/$id"/parts/part-*.bins.h5 -o "$out/exclusion-4d/$id.profile.tsv"
  echo "analyse.sh: $id ($state): $bundle/$id.profile.tsv"
  profiles+=("$bundle/$id.profile.tsv") wide+=("$out/exclusion-4d/$id.profile.tsv")
  torques+=(--wall-torques "$data/$id/parts/torque.part-*.txt")
done < "$runs"
[ ${#profiles[@]} -gt 0 ] || { echo "analyse.sh: no run has sampled parts" >&2; exit 1; }
"$build/ngf-annulus" --params "$params" --headline "$headline" "${profiles[@]}" "${torques[@]}" --shells "$out/shells.tsv" --report "$out/README.md" \
  --figures "$out/figures" -o "$out/annulus.tsv"
"$build/ngf-annulus" --params "$params" --headline "$headline" "${wide[@]}" --report "$out/exclusion-4d/README.md" -o "$out/exclusion-4d/annulus.tsv"
echo "analyse.sh: $out/README.md, $out/figures/annulus_omega.png (and the 4 d exclusion in $out/exclusion-4d)"
