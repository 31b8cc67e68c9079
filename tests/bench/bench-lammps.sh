#!/usr/bin/env bash
# LAMMPS cost study (issue 3, "simulate only the effects a scene calls for"): microseconds per
# atom-step of the sampled stage of our deck (scale-bench.lmp: the small scale's 1926 grains, short
# stages) as shipped, with each unneeded effect switched on alone, and with all of them on; plus a
# stand-in for LAMMPS's bench/in.chute on the same lmp. One core each, median of REPEAT runs (run it on
# an idle machine: a single run moved by 20 % while other work shared the cores).
# Second table: each family's deck (planar-V1, gravity-P1-V1, chute-fv-90) at each scale (ci, small,
# paper: the scale's grain count and stiffness, short stages), against the same stand-in.
# Usage: tests/bench/bench-lammps.sh [WORKDIR] [REPEAT] [SECTIONS]   (SECTIONS: "variants scales")
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-$here/results/bench-lammps}
repeat=${2:-3}
sections=${3:-variants scales}
mkdir -p "$work"
us_per_atom_step() {  # the last "Loop time of T on P procs for N steps with A atoms" of a log
  awk '/^Loop time of/ {t = $4; p = $6; n = $9; a = $12} END {printf "%.4f", t * p / (n * a) * 1e6}' "$1"
}
median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
# the reference first: every table quotes ratios to it
ref=$(for r in $(seq "$repeat"); do
  (cd "$work" && lmp -in "$here/lammps-inputs/bench/in.chute" -log chute-$r.log -screen none)
  us_per_atom_step "$work/chute-$r.log"; echo
done | median)
echo "in.chute stand-in (34400 grains, LAMMPS's pair style and parameters): $ref µs/atom-step, median of $repeat"
echo
if [[ " $sections " == *" variants "* ]]; then
  printf "| flow | variant | µs/atom-step | ratio to the shipped deck |\n|---|---|---|---|\n"
  for flow in planar-V1 chute-fv-90; do
    base=
    for variant in shipped gravity wallpairs stress thermo all; do
      args=()
      case $variant in
        gravity) args=(-var bench_gravity 1) ;;
        wallpairs) args=(-var bench_wallpairs 1) ;;
        stress) args=(-var bench_stress 1) ;;
        thermo) args=(-var bench_thermo 1) ;;
        all) args=(-var bench_gravity 1 -var bench_wallpairs 1 -var bench_stress 1 -var bench_thermo 1) ;;
      esac
      c=$(for r in $(seq "$repeat"); do
        out=$work/$flow-$variant-$r
        rm -rf "$out"
        "$here/lammps-inputs/run-flow.sh" "$flow" bench "$out" 1 "${args[@]}" > /dev/null
        us_per_atom_step "$out/log.lammps"; echo
      done | median)
      [ -n "$base" ] || base=$c
      printf "| %s | %s | %s | %s |\n" "$flow" "$variant" "$c" "$(awk -v a="$c" -v b="$base" 'BEGIN {printf "%.2f", a / b}')"
    done
  done
fi
if [[ " $sections " == *" scales "* ]]; then
  # short stages (the chute's dilation shear at strain 1, as in scale-bench.lmp): the cost per atom-step
  # is that of the sampled stage, not of the physics. The paper scale settles in 10^5 steps here (its
  # deck: 2*10^5) and is run once (~2 min per family on one core).
  # the stage lengths of scale-bench.lmp, so the two tables compare (with a 2000-step pre-shear and
  # a 10000-step sample the same system measured ~40 % more per atom-step: the flow had just started)
  short=(-var steps_steady_min 10000 -var steps_steady_max 10000 -var steps_sample_min 20000 -var steps_sample_max 20000
         -var steps_steady_chute 10000 -var steps_sample_chute 20000 -var frames 10 -var strain_dilate 1)
  printf "\n| scale | flow | grains | κ | µs/atom-step | ratio to in.chute |\n|---|---|---|---|---|---|\n"
  for scale in ci small paper; do
    reps=$repeat
    extra=()
    [ "$scale" = paper ] && { reps=1; extra=(-var steps_settle 100000 -var steps_press 20000); }
    for flow in planar-V1 gravity-P1-V1 chute-fv-90; do
      out=$work/scale-$scale-$flow
      c=$(for r in $(seq "$reps"); do
        rm -rf "$out"
        "$here/lammps-inputs/run-flow.sh" "$flow" "$scale" "$out" 1 "${short[@]}" "${extra[@]}" > /dev/null
        us_per_atom_step "$out/log.lammps"; echo
      done | median)
      printf "| %s | %s | %s | %s | %s | %s |\n" "$scale" "$flow" "$(awk '$1 == "n_grains_flow" {f = $3} $1 == "n_grains_walls" {w = $3} END {print f + w}' "$out/meta.$flow.txt")" \
        "$(awk '$1 == "kappa" {print $3}' "$out/meta.$flow.txt")" "$c" "$(awk -v a="$c" -v b="$ref" 'BEGIN {printf "%.2f", a / b}')"
    done
  done
fi
