#!/usr/bin/env bash
# LAMMPS cost study (issue 3, "simulate only the effects a scene calls for"): microseconds per
# atom-step of the sampled stage of our deck (scale-bench.lmp: the small scale's 1926 grains, short
# stages) as shipped, with each unneeded effect switched on alone, and with all of them on; plus a
# stand-in for LAMMPS's bench/in.chute on the same lmp. One core each, median of REPEAT runs (run it on
# an idle machine: a single run moved by 20 % while other work shared the cores).
# Usage: tests/bench/bench-lammps.sh [WORKDIR] [REPEAT]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-$here/results/bench-lammps}
repeat=${2:-3}
mkdir -p "$work"
us_per_atom_step() {  # the last "Loop time of T on P procs for N steps with A atoms" of a log
  awk '/^Loop time of/ {t = $4; p = $6; n = $9; a = $12} END {printf "%.4f", t * p / (n * a) * 1e6}' "$1"
}
median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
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
c=$(for r in $(seq "$repeat"); do
  (cd "$work" && lmp -in "$here/lammps-inputs/bench/in.chute" -log chute-$r.log -screen none)
  us_per_atom_step "$work/chute-$r.log"; echo
done | median)
printf "| in.chute stand-in (lj, 34400 grains) | — | %s | — |\n" "$c"
