#!/usr/bin/env bash
# Our annular shear deck (lammps-inputs/in.annulus, issue 45) at a small size, through ngf-bin --cylinder and
# ngf-average, checked against what the deck measures on its own and what steady annular flow must show:
# the flow holds the outer cylinder's load (the profile's mean P within 35 % of it: a short window); the
# torque the analysis finds from the stress, 2 pi r^2 sigma_rt, is the torque LAMMPS sums on each cylinder
# (r x F of its grains, per unit length) within 25 %, and the balance check passes; the angular velocity
# falls from the inner cylinder outward by more than a decade (the creeping side of the gap); the bulk is
# a packing (Phi 0.55-0.66).
# Usage: annulus.sh SOURCE_DIR BUILD_DIR WORKDIR
set -euo pipefail
src=$1 build=$2 work=$3
fail() { echo "annulus: $*"; exit 1; }
command -v lmp > /dev/null || { [ "${CI:-}" = true ] && fail "no lmp, and CI may not skip"; echo "annulus: SKIPPED: no lmp"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
lmp -in "$src/lammps-inputs/in.annulus" -var deckdir "$src/lammps-inputs" -var outdir . -var steps_pack 40000 -var steps_press 30000 \
  -var steps_shear 40000 -var steps_sample 8000 -var frames 8 -var thermo_every 10000 -log log.lammps -screen none > /dev/null ||
  { tail -5 log.lammps; fail "lmp failed"; }
"$build/ngf-bin" -q --cylinder 0,0 --meta meta.annulus.txt dump.annulus.txt -o shells.h5
rc=0; "$build/ngf-average" -q --min-strain 0 --check-equilibrium shells.h5 -o profile.tsv 2> average.err || rc=$?
[ $rc -eq 0 ] || fail "the balance check failed (exit $rc): $(cat average.err)"
grep -q '^# geometry = cylindrical shells' profile.tsv || fail "the profile is not one of shells"
meta() { awk -v k="$1" '$1 == k && $2 == "=" {print $3}' meta.annulus.txt; }
hdr() { sed -n "s/^# $1 = //p" profile.tsv; }
P0=$(awk '$1 == "variable" && $2 == "P0" {print $4}' "$src/lammps-inputs/material.lmp")
# the profile: every shell's P, omega, Phi (the unflagged ones' means, and omega at both ends of the grains)
read -r n P phi w_in w_out < <(awk -F'\t' '
  /^#layer/ {for (i = 1; i <= NF; i++) {h = $i; sub(/\[.*/, "", h); sub(/^#/, "", h); c[h] = i}; next} /^#/ {next}
  {rows++; w[rows] = $c["angular_velocity"]}
  $c["flags"] == 0 {n++; P += $c["pressure"]; phi += $c["packing_fraction"]}
  END {printf "%d %.4g %.4f %.4g %.4g\n", n, P / n, phi / n, w[2], w[rows - 1]}' profile.tsv)
[ "$n" -ge 3 ] || fail "only $n unflagged shells"
awk -v p="$P" -v t="$P0" 'BEGIN {r = p / t - 1; exit !(r < 0.35 && r > -0.35)}' || fail "mean P $P Pa against the load $P0 Pa"
awk -v x="$phi" 'BEGIN {exit !(x > 0.55 && x < 0.66)}' || fail "packing fraction $phi, not 0.55-0.66"
awk -v a="$w_in" -v b="$w_out" 'BEGIN {exit !(a > 10 * (b < 0 ? -b : b))}' || fail "omega $w_in near the inner cylinder, $w_out near the outer: not a decade apart"
# the torques: LAMMPS's on each cylinder over the sampled frames (per unit length) against the profile's
T=$(hdr torque_per_length_N)
Lz=$(awk '$1 == "variable" && $2 == "Lz_d" {print $4}' "$src/lammps-inputs/in.annulus")
read -r ti to < <(awk -v L="$(meta d_m)" -v n="$Lz" '!/^#/ {a += $4; b += $5; k++} END {printf "%.5g %.5g\n", a / k / (n * L), b / k / (n * L)}' torque.annulus.txt)
awk -v t="$T" -v i="$ti" -v o="$to" 'BEGIN {ri = t / i - 1; ro = -t / o - 1; exit !(ri < 0.25 && ri > -0.25 && ro < 0.25 && ro > -0.25)}' ||
  fail "torque per length: the stress gives $T N, LAMMPS $ti N on the inner cylinder and $to N on the outer"
echo "annulus: $n shells, P $P Pa (load $P0), Phi $phi, omega $w_in -> $w_out 1/s, torque per length $T N (LAMMPS: $ti inner, $to outer); balance passed"
