#!/usr/bin/env bash
# Runs one flow at ci scale with the stock decks and checks what the run must deliver: lmp succeeds,
# the dump has every frame, the metadata file is complete (no unexpanded variables), the log has the
# steady-state thermo columns, and in a pressure-controlled run the top wall's mean pressure over the
# sampled stage, and its contact part alone, match P_wall within 5 %. Usage: ci-flow.sh LAMMPS_INPUTS_DIR FLOW WORKDIR
set -euo pipefail
inputs=$1 flow=$2 work=$3
rm -rf "$work/$flow"
"$inputs/run-flow.sh" "$flow" ci "$work/$flow" || { tail -5 "$work/$flow/log.lammps"; exit 1; }
cd "$work/$flow"
meta=meta.$flow.txt
fail() { echo "ci-flow $flow: $*"; exit 1; }
[ -f "$meta" ] || fail "no $meta"
for key in flow family top_bc scale V_f P_f G_f theta_deg P_wall_Pa V_wall_m_per_s gravity_m_per_s2 \
           rho_s_kg_per_m3 d_m polydispersity kn_N_per_m kappa gamman_per_s restitution_target mu_c dt_s \
           dump_interval_steps frames steps_preshear steps_sample flow_types bottom_wall_types top_wall_types \
           n_grains_flow lammps_version; do
  grep -q "^$key = ." "$meta" || fail "metadata key '$key' missing or empty"
done
! grep -q '\${\|\$(' "$meta" || fail "unexpanded LAMMPS variable in $meta"
grep -q "^flow = $flow$" "$meta" || fail "flow name in $meta"
frames=$(awk '$1 == "frames" {print $3}' "$meta")
got=$(zstd -dc "dump.$flow.txt.zst" | grep -c "ITEM: TIMESTEP")
[ "$got" -eq $((frames + 1)) ] || fail "dump has $got frames, expected $((frames + 1))"
grep -q "v_wall_top_z v_wall_pressure v_gap v_strain v_flow_vx" log.lammps || fail "thermo columns missing"
topbc=$(awk '$1 == "top_bc" {print $3}' "$meta")
pwall=$(awk '$1 == "P_wall_Pa" {print $3}' "$meta")
pmean=$(awk '/^MEAN_TOP_WALL_PRESSURE/ {print $2}' log.lammps | tail -1)
[ -n "$pmean" ] || fail "no MEAN_TOP_WALL_PRESSURE in log.lammps"
pcontact=$(awk '/^MEAN_TOP_WALL_CONTACT_PRESSURE/ {print $2}' log.lammps | tail -1)
[ -n "$pcontact" ] || fail "no MEAN_TOP_WALL_CONTACT_PRESSURE in log.lammps (the wall's contact force)"
if [ "$topbc" = pressure ]; then
  awk -v p="$pmean" -v w="$pwall" 'BEGIN {r = p / w - 1; exit !(r < 0.05 && r > -0.05)}' ||
    fail "mean top-wall pressure $pmean Pa vs P_wall $pwall Pa: more than 5 % apart"
  # the wall's own contacts carry the load once it has stopped moving; its damping, the rest
  awk -v p="$pcontact" -v w="$pwall" 'BEGIN {r = p / w - 1; exit !(r < 0.05 && r > -0.05)}' ||
    fail "mean top-wall contact pressure $pcontact Pa vs P_wall $pwall Pa: more than 5 % apart"
  echo "ci-flow $flow: mean top-wall pressure $pmean Pa (contacts $pcontact Pa), P_wall $pwall Pa"
else
  awk -v p="$pmean" 'BEGIN {exit !(p > 0)}' || fail "fixed wall carries no load ($pmean Pa)"
  [ "$pcontact" = "$pmean" ] || fail "a fixed wall has no damping: contact pressure $pcontact Pa differs from $pmean Pa"
  echo "ci-flow $flow: fixed volume, mean top-wall pressure $pmean Pa"
fi
# a chute must flow: its mean v_x at the end of the pre-shear above 1 % of sqrt(P0/rho_s) (a first long
# chute-p-90, loaded at rest, stayed jammed at ~1e-6 m/s; it is now loaded from P0 while it flows)
family=$(awk '$1 == "family" {print $3}' "$meta")
p0=$(awk '$1 == "kn_N_per_m" {kn = $3} $1 == "kappa" {k = $3} $1 == "d_m" {d = $3} END {print kn / (k * d)}' "$meta")
rho=$(awk '$1 == "rho_s_kg_per_m3" {print $3}' "$meta")
if [ "$family" = chute ]; then
  vx=$(awk '/Step v_wall_top_z v_wall_pressure v_gap v_strain v_flow_vx *$/ {f = 1; next} /^Loop/ {f = 0} f && /^ +[0-9]/ {v = $6} END {print v}' log.lammps)
  awk -v v="$vx" -v p="$p0" -v r="$rho" 'BEGIN {exit !(v > 0.01 * sqrt(p / r))}' ||
    fail "the chute does not flow: mean v_x $vx m/s at the end of the pre-shear (sqrt(P0/rho_s) = $(awk -v p="$p0" -v r="$rho" 'BEGIN {print sqrt(p / r)}') m/s)"
  echo "ci-flow $flow: flows, mean v_x $vx m/s at the end of the pre-shear"
fi
# a load ramp (chute-p-90): pressurised at P0 (the pressurising stage's last wall pressure within 5 %)
ramp=$(awk '$1 == "P_wall_ramp_steps" {print $3}' "$meta")
if [ "${ramp:-0}" -gt 0 ]; then
  pend=$(awk '/Step v_wall_top_z v_wall_pressure v_gap *$/ {f = 1; next} /^Loop/ {if (f) p = last; f = 0} f && /^ +[0-9]/ {last = $3} END {print p}' log.lammps)
  awk -v p="$pend" -v p0="$p0" 'BEGIN {r = p / p0 - 1; exit !(r < 0.05 && r > -0.05)}' ||
    fail "a load ramp from P0: the pressurising stage ended at $pend Pa, P0 = $p0 Pa"
  echo "ci-flow $flow: pressurised at $pend Pa (P0 $p0 Pa), then ramped to P_wall over $ramp steps"
fi
echo "ci-flow $flow: $got frames, metadata complete"
