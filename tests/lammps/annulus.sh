#!/usr/bin/env bash
# Our annular shear deck (lammps-inputs/in.annulus, issue 45) at a small size, through ngf-bin --cylinder and
# ngf-average, checked against what the deck measures on its own and what steady annular flow must show:
# the flow holds the outer cylinder's load (the profile's mean P within 35 % of it: a short window); the
# torque the analysis finds from the stress, 2 pi r^2 sigma_rt, is the torque LAMMPS sums on each cylinder
# (r x F of its grains, per unit length) within 25 %, and the balance check passes; the angular velocity
# falls from the inner cylinder outward by more than a decade (the creeping side of the gap); the bulk is
# a packing (Phi 0.55-0.66).
# The chain's own checks: its legs resume from each checkpoint exactly (a process without the contact history
# is refused), the parts become layer data with the axis from the metadata.
# Usage: annulus.sh SOURCE_DIR BUILD_DIR WORKDIR
set -euo pipefail
src=$1 build=$2 work=$3
fail() { echo "annulus: $*"; exit 1; }
command -v lmp > /dev/null || { [ "${CI:-}" = true ] && fail "no lmp, and CI may not skip"; echo "annulus: SKIPPED: no lmp"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# the chain at a small size (lammps-inputs/run-annulus.sh): packing and press, an approach of three legs, two
# sampled parts, each a process resumed from the one before's checkpoint (whose torques in.annulus checks)
rc=0
STEPS_PACK=40000 STEPS_PRESS=30000 APPROACH_TRAVEL_D=6 PART_TRAVEL_D=2 GOAL_TRAVEL_D=4 PART_FRAMES=5 NGF_BIN="$build/ngf-bin" \
  "$src/lammps-inputs/run-annulus.sh" 0.3 annulus -var Ri_d 6 -var Ro_d 14 > chain.out 2>&1 || rc=$?
[ $rc -eq 0 ] || fail "the chain failed (exit $rc): $(tail -2 chain.out)"
legs=$(awk '!/^#/' annulus/ledger.tsv | wc -l)
[ "$legs" -eq 6 ] || fail "$legs legs in the ledger, not 6 (press, 3 approach, 2 sampled): $(cat annulus/ledger.tsv)"
[ "$(for f in annulus/log.leg-*.lammps.zst; do zstd -dcq "$f"; done | grep -c '^CONTINUITY')" -eq 5 ] || fail "not 5 checkpoints read back as written"
[ ! -e annulus/parts/dump.part-0001.txt.zst ] && [ -s annulus/parts/part-0002.bins.h5 ] || fail "the parts are not layer data"
# a resumed process whose pair style lost the contact history is refused (the torques across the checkpoint)
ck=$(ls annulus/chain/ckpt_*.state.lmp | tail -1) && ck=${ck%.state.lmp}
(cd annulus && lmp -in deck/in.annulus -log ../drop.log -screen none -var deckdir deck -var outdir /tmp -var Vi_V0 0.3 -var Ri_d 6 -var Ro_d 14 \
   -var resume "chain/$(basename "$ck")" -var steps_flow 10 -var steps_sample 0 -var test_drop_history 1 > /dev/null) &&
  fail "a resume without the contact history ran on"
grep -q "^ERROR: the state read from .* is not the one written" drop.log || fail "the lost history was not the error: $(grep -m1 ERROR drop.log)"
cd annulus
"$build/ngf-average" -q --min-strain 0 --check-equilibrium parts/part-*.bins.h5 -o profile.tsv 2> average.err || rc=$?
[ $rc -eq 0 ] || fail "the balance check failed (exit $rc): $(cat average.err)"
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
read -r ti to < <(cat parts/torque.part-*.txt | awk -v L="$(meta length_z_m)" '!/^#/ {a += $4; b += $5; k++} END {printf "%.5g %.5g\n", a / k / L, b / k / L}')
awk -v t="$T" -v i="$ti" -v o="$to" 'BEGIN {ri = t / i - 1; ro = -t / o - 1; exit !(ri < 0.25 && ri > -0.25 && ro < 0.25 && ro > -0.25)}' ||
  fail "torque per length: the stress gives $T N, LAMMPS $ti N on the inner cylinder and $to N on the outer"
echo "annulus: $n shells, P $P Pa (load $P0), Phi $phi, omega $w_in -> $w_out 1/s, torque per length $T N (LAMMPS: $ti inner, $to outer); balance passed"
