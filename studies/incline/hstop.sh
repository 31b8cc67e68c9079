#!/usr/bin/env bash
# The stopping height at one angle, measured (issue 32): a bisection in the layer's grain count between a
# layer that stops and one that flows. Each test (lammps-inputs/in.incline) settles the layer, flows it at
# THETA + start_offset_deg for start_tau, lowers it to THETA and runs it for at most t_max_tau; it has
# stopped when the kinetic energy per grain above the base stays below 1e-4 m G d for 20 tau (the deck's
# criterion; STOP_KE and STOP_TAU change it). A test that ends quiet but not yet for 20 tau is undecided and run again twice as long.
#   hstop.sh THETA N_LO N_HI OUT.tsv [TOL_D]    (N_*: all grains on 10 d x 10 d, the base's ~350 among them:
#   600 give H = 2.7 d, 1200 give 8.3 d; TOL_D: the bracket in H, 1 d; BOX_D=20: a 20 d x 20 d cell, 4x the grains;
#   SEED: another random packing and base, for the scatter between repeats)
# Appends one row per test to OUT.tsv (theta, grains, H/d, result, tau run, CPU s) and, when the bracket
# is below TOL_D (or one lattice row wide), a final "#h_stop" line: the bracket's ends and its midpoint with
# half its width. What to test next, and when the bracket is closed, is ngf-study bracket's (stats/bracket.hpp:
# a layer already decided in OUT.tsv is taken from it, so called again on the same file, even with other
# N_LO N_HI, the bisection resumes; an undecided one is run again twice as long). BUILD: the tools (build/).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD:-$root/build}
theta=${1:?usage: hstop.sh THETA N_LO N_HI OUT.tsv [TOL_D]} lo=${2:?} hi=${3:?} out=${4:?} tol=${5:-1}
start_offset=${START_OFFSET_DEG:-4} start_tau=${START_TAU:-50} tmax_tau=${T_MAX_TAU:-300} kappa=${KAPPA:-5e4}
# the stopping criterion (in.incline's defaults: 1e-4 m G d for 20 tau); a stricter one tests the bracket's
# dependence on it
stop_ke=${STOP_KE:-1e-4} stop_tau=${STOP_TAU:-20}
# the cell: BOX_D d x BOX_D d (10; N scales with its area)
box=${BOX_D:-10}
# the random draw (in.incline's seed: the lattice's jitter and the diameters, hence the base too): SEED
# repeats a bracket's tests with another packing, the run-to-run scatter a single bisection does not show
# (unset: the deck's own seed, named in one place, in.incline)
seed_args=() seed_note=""
[ -z "${SEED:-}" ] || { seed_args=(-var seed "$SEED"); seed_note="; seed $SEED"; }
steps_per_tau=$("$build/ngf-study" steps --kappa "$kappa" --per-tau)  # (core/material.hpp)
[ -s "$out" ] || printf '# stopped: kinetic energy per grain < %s m G d for %s tau within %s tau at theta, after %s tau at theta + %s deg; kappa %s; cell %s d x %s d%s\n#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n' \
  "$stop_ke" "$stop_tau" "$tmax_tau" "$start_tau" "$start_offset" "$kappa" "$box" "$box" "$seed_note" > "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# one test: prints "result H_d"
test_layer() {
  local n=$1 tau=$2
  /usr/bin/time -f "%U %S" -o "$work/time" lmp -in "$root/lammps-inputs/in.incline" -var deckdir "$root/lammps-inputs" \
    -var outdir "$work" -var kappa "$kappa" -var theta "$theta" -var theta_start "$(awk -v t="$theta" -v o="$start_offset" 'BEGIN {print t + o}')" \
    -var steps_start $((start_tau * steps_per_tau)) -var n_grains "$n" -var steps_flow $((tau * steps_per_tau)) \
    -var steps_sample 0 -var stop_ke "$stop_ke" -var stop_time_tau "$stop_tau" -var box_x_d "$box" -var box_y_d "$box" "${seed_args[@]}" \
    -log "$work/log.lammps" -screen none > /dev/null || { tail -3 "$work/log.lammps" >&2; return 1; }
  local line result h cpu
  line=$(grep -E '^(STOPPED|FLOWING|UNDECIDED) ' "$work/log.lammps" | tail -1)
  result=$(awk '{print tolower($1)}' <<<"$line")
  h=$(awk '{for (i = 1; i < NF; i++) if ($i == "H_d") printf "%.3f", $(i + 1)}' <<<"$line")
  cpu=$(awk '{printf "%.1f", $1 + $2}' "$work/time")
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$theta" "$n" "$h" "$result" "$tau" "$cpu" >> "$out"
  echo "$result $h"
}
# the deck fills whole lattice rows of floor(BOX_D/1.6)^2 grains (in.incline's px, py and rows): grain
# counts in one row make the same layer, so the bisection runs over rows (one row ~0.33 d of H)
per_row=$(awk -v b="$box" 'BEGIN {p = int(b / 1.6); print p * p}')
while :; do
  step=$("$build/ngf-study" bracket "$out" --lo "$lo" --hi "$hi" --grains-per-row "$per_row" --tolerance "$tol" --tau "$tmax_tau") || exit 1
  case $step in
    test*) read -r _ n tau <<<"$step"; test_layer "$n" "$tau" > /dev/null || exit 1 ;;  # (a failed lmp stops the bisection)
    '#h_stop'*) printf '%s\n' "$step" >> "$out"; break ;;
    done) step=$(grep '^#h_stop' "$out"); break ;;  # (closed by an earlier call)
    *) echo "hstop: ngf-study bracket said '$step'" >&2; exit 1 ;;
  esac
done
IFS=$'\t' read -r _ _ h_lo h_hi _ <<<"$step"
echo "hstop: theta $theta: h_stop between $h_lo d (stops) and $h_hi d (flows)"
