#!/usr/bin/env bash
# Our 2-D deck (lammps-inputs/in.planar-2d: disks, dimension 2, planar shear under a load per length)
# through ngf-bin and ngf-average, checked against what the deck measures on its own: the disks carry the
# paper's sphere masses (m = rho_s pi/6 d^3, from the dump); the run is found 2-D and labelled so; the
# area fraction lies where sheared 2-D packings do (0.78-0.82); sigma_zz is uniform and equal to minus
# the contact pressure on the top wall (the wall's own contact force per length, which the packing
# balances while it still dilates: the load itself is held by the contacts and the wall's damping), and
# the equilibrium check passes.
# Usage: planar-2d.sh SOURCE_DIR BUILD_DIR WORKDIR
set -euo pipefail
src=$1 build=$2 work=$3
fail() { echo "planar-2d: $*"; exit 1; }
command -v lmp > /dev/null || { [ "${CI:-}" = true ] && fail "no lmp, and CI may not skip"; echo "planar-2d: SKIPPED: no lmp"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
lmp -in "$src/lammps-inputs/in.planar-2d" -var deckdir "$src/lammps-inputs" -var outdir . -log log.lammps -screen none > /dev/null ||
  { tail -5 log.lammps; fail "lmp failed"; }
meta() { awk -v k="$1" '$1 == k && $2 == "=" {print $3}' meta.planar-2d.txt; }
# the flowing disks' masses: the paper's sphere's for each diameter (LAMMPS's set density in 2-D; the top
# wall's grains have their mean mass)
zstdcat dump.planar-2d.txt.zst | awk -v rho="$(awk '$1 == "variable" && $2 == "rho_s" {print $4}' "$src/lammps-inputs/material.lmp")" '
  /ITEM: ATOMS/ {on = ++frame == 1; next} /ITEM/ {on = 0} on && $2 == 1 {r = $4 / (rho * 3.141592653589793 / 6 * $3 ^ 3) - 1; if (r > 1e-6 || r < -1e-6) bad++}
  END {exit bad > 0}' || fail "the disks' masses are not rho_s pi/6 d^3"
"$build/ngf-bin" -q --axis y --meta meta.planar-2d.txt dump.planar-2d.txt.zst -o bins.h5
p=$(meta P_wall_contact_Pa_m)
# (the contacts' share of the wall's load, not the nominal P_wall the metadata carry: --trust says it is meant)
rc=0; "$build/ngf-average" -q --min-strain 0 --wall-pressure "$p" --trust wall-pressure --check-equilibrium bins.h5 -o profile.tsv 2> average.err || rc=$?
[ $rc -eq 0 ] || fail "equilibrium check failed (exit $rc): $(cat average.err)"
grep -q '^# dimension = 2' profile.tsv && grep -q 'stress_zz\[N/m\]' profile.tsv && grep -q '^# rho_s_kg_per_m2 = ' profile.tsv ||
  fail "the profile is not labelled 2-D"
# the unflagged layers' mean area fraction, sigma_zz against -p and its spread across the layers
read -r n phi szz rms < <(awk -F'\t' -v p="$p" '
  /^#layer/ {for (i = 1; i <= NF; i++) {h = $i; sub(/\[.*/, "", h); sub(/^#/, "", h); c[h] = i}; next} /^#/ {next}
  $c["flags"] == 0 {n++; phi += $c["packing_fraction"]; s += $c["stress_zz"]; r = $c["stress_zz"] / -p - 1; q += r * r}
  END {printf "%d %.4f %.5g %.4f\n", n, phi / n, s / n, sqrt(q / n)}' profile.tsv)
[ "$n" -ge 15 ] || fail "only $n unflagged layers"
awk -v x="$phi" 'BEGIN {exit !(x > 0.78 && x < 0.82)}' || fail "area fraction $phi, not 0.78-0.82"
awk -v s="$szz" -v p="$p" 'BEGIN {r = -s / p - 1; exit !(r < 0.05 && r > -0.05)}' || fail "mean sigma_zz $szz N/m against -$p"
awk -v r="$rms" 'BEGIN {exit !(r < 0.06)}' || fail "sigma_zz across the layers: RMS relative deviation $rms from -$p"
echo "planar-2d: $n layers, area fraction $phi, sigma_zz $szz N/m against the wall's contact pressure $p (RMS across layers $rms); equilibrium check passed"
