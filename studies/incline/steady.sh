#!/usr/bin/env bash
# A steady incline flow, measured (issue 32): a chain (lammps-inputs/run-incline.sh) at THETA with N grains
# on the base (its ~350 among them) in data-samples/incline/chains/incline-THETA-N, committed as it goes
# (its parts' layer data, the ledger, the last two checkpoints): called again, it resumes. The plan is the
# chain's (from the environment at its first call: APPROACH_TAU 600 tau of approach, then GOAL_TAU 150
# tau sampled in parts of PART_TAU 50, PART_FRAMES 50 frames each; KAPPA 5e4). When the chain is done:
# ngf-average over its parts with --check-equilibrium (the free-surface balance and mu = tan(theta)),
# and the steadiness, stated not assumed: the layer's mean velocity (in.incline's flow-velocity.txt, one
# mean per part) over the first and the last half of the parts, and the drift between them.
#   steady.sh THETA N OUT_PROFILE [BUILD]
# Exit 75 when the chain was stopped (call again to go on). When done, appends a row to
# studies/incline/data/steady.tsv (theta, grains, H_d, tau run, mean velocity of both halves, drift, CPU s
# from the chain's ledger, the profile, whether the checks passed, the chain) and writes OUT_PROFILE.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
theta=${1:?usage: steady.sh THETA N OUT_PROFILE [BUILD]} n=${2:?} out=${3:?} build=${4:-$root/build}
flow=incline-$theta-$n
chain=$root/data-samples/incline/chains/$flow
rc=0; NGF_BIN=$build/ngf-bin "$root/lammps-inputs/run-incline.sh" "$theta" "$n" "$chain" || rc=$?
[ $rc -eq 0 ] || exit $rc
plan() { awk -v k="$1" '$1 == k {print $2}' "$chain/chain/plan"; }
h=$(awk '$1 == "H_d" {print $3}' "$chain/meta.$flow.txt")
# the halves of the per-part mean velocity and their drift (ngf-study halves: a part redone after a stop
# appears twice, its last line counts)
read -r v1 v2 drift < <("$build/ngf-study" halves "$chain/flow-velocity.txt") ||
  { echo "steady.sh: $flow: no steadiness test from $chain/flow-velocity.txt" >&2; exit 1; }
# the checks (equilibrium, mu = tan(theta), ngf-average's own steadiness test) failing is a result, kept
# with the profile: exit 3 is recorded, anything else is an error
err=$(mktemp)
trap 'rm -f "$err"' EXIT
rc=0; "$build/ngf-average" -q --min-strain 1 --check-equilibrium "$chain"/parts/part-*.bins.h5 -o "$out" 2> "$err" || rc=$?
[ $rc -eq 0 ] || [ $rc -eq 3 ] || { cat "$err" >&2; exit 1; }
checks=$([ $rc -eq 0 ] && echo passed || echo "failed: $(grep -m1 -E 'FAILED|failed' "$err" | cut -c1-120)")
cpu=$("$build/ngf-study" ledger --chain "$chain/ledger.tsv" | awk -F'\t' '$1 == "total" {print $4}')
tau=$(awk -v a="$(plan approach_tau)" -v g="$(plan goal_tau)" 'BEGIN {print a + g}')
ledger=$here/data/steady.tsv
[ -s "$ledger" ] || printf '#theta_deg\tn_grains\tH_d\ttau_run\tv_first_half_m_per_s\tv_second_half_m_per_s\tdrift\tcpu_s\tprofile\tchecks\tchain\n' > "$ledger"
printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$theta" "$n" "$h" "$tau" "$v1" "$v2" "$drift" "$cpu" "${out#$root/}" "$checks" "${chain#$root/}" >> "$ledger"
echo "steady.sh: theta $theta, $n grains, H = $h d: mean velocity $v1 then $v2 m/s (drift $drift), $cpu CPU s, checks $checks -> $out"
