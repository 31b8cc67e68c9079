#!/usr/bin/env bash
# Stage 2 of the accuracy study: our tools over the LAMMPS runs of runs.tsv, what they made listed in a plan
# (OUT/analysis/plan.tsv, io/accuracy_plan.hpp), and every number computed from it by ngf-study accuracy:
# each knob's table (OUT/tables), the plot's data (OUT/plot, drawn by accuracy-cost.gp) and OUT/README.md.
# This script runs tools and names files; it computes nothing. Usage: analyse.sh OUT BUILD
# Accuracy is measured against the best-resolved run of each series (ngf-accuracy -r); the yardstick
# laws are the fit of the 20 bundled small-scale profiles (data-samples/profiles-small).
# Costs: CPU seconds (user + sys) of lmp from each run's time.txt, of our tools from /usr/bin/time, of
# the PDE solver from its own timer (solve_seconds, median of 5).
set -euo pipefail
out=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
a=$out/analysis
mkdir -p "$a"
say() { echo "accuracy-study: $*" >&2; }
# timed TIMEFILE CMD...: runs CMD, appends its CPU seconds to TIMEFILE
timed() { local f=$1; shift; /usr/bin/time -f "%U s user, %S s sys" -a -o "$f" "$@"; }
plan=$a/plan.tsv
printf '# accuracy_plan = ngf-accuracy-plan 1\n' > "$plan.tmp"
row() { local IFS=$'\t'; printf '%s\n' "$*" >> "$plan.tmp"; }
# field ID N: field N of run ID's row in runs.tsv
field() { awk -F'\t' -v i="$1" -v n="$2" '!/^#/ && $1 == i {print $n}' "$here/runs.tsv"; }

row scale "$root/lammps-inputs/scale-small.lmp"
# ---- the yardstick laws
params=$a/parameters.tsv
[ -s "$params" ] || "$build/ngf-fit" -q "$root"/data-samples/profiles-small/*.profile.tsv -o "$params"

# ---- every run: layer data and profile (full window, default settings), with our tools' CPU time
for r in $(awk -F'\t' '!/^#/ && $1 != "id" {print $1}' "$here/runs.tsv"); do
  d=$out/runs/$r
  [ -f "$d/.done" ] || { say "run $r missing (make -C studies/accuracy runs)"; exit 1; }
  flow=$(field "$r" 2)
  mkdir -p "$a/$r"
  if [ ! -s "$a/$r/profile.tsv" ]; then
    rm -f "$a/$r/tools.time"
    timed "$a/$r/tools.time" "$build/ngf-bin" -q --meta "$d/meta.$flow.txt" "$d/dump.$flow.txt.zst" -o "$a/$r/bins.h5"
    timed "$a/$r/tools.time" "$build/ngf-average" -q "$a/$r/bins.h5" -o "$a/$r/profile.tsv"
  fi
  row run "$r" "$flow" "$(field "$r" 3)" "$d"
done

# ---- 1. frames: N and the interval (dense base runs: 1000 frames over the sampled window); the selections,
# their frame ranges and strain criteria are ngf-study's
say "frames"
for flow in planar-V1 gravity-P1-V1; do
  r=base-$flow
  f=$a/frames/$flow
  mkdir -p "$f"
  ref=$f/stride-1.tsv
  while IFS=$'\t' read -r sel spec ms; do
    p=$f/$sel.tsv
    [ -s "$p" ] || { : > "$f/$sel.time"; timed "$f/$sel.time" "$build/ngf-average" -q --min-strain "$ms" --frames "$spec" "$a/$r/bins.h5" -o "$p"; }
    # the naive error (every frame its own block) for N_eff
    [ -s "$f/$sel.naive.tsv" ] || "$build/ngf-average" -q --min-strain "$ms" --block-frames 1 --frames "$spec" "$a/$r/bins.h5" -o "$f/$sel.naive.tsv"
    "$build/ngf-accuracy" -r "$ref" "$p" -o "$f/$sel.acc.tsv"
    "$build/ngf-accuracy" "$f/$sel.naive.tsv" -o "$f/$sel.naive.acc.tsv"
    row frames "$r" "$sel" "$a/$r/tools.time" "$f/$sel.time" "$f/$sel.acc.tsv" "$f/$sel.naive.acc.tsv"
  done < <("$build/ngf-study" accuracy-selections "$out/runs/$r/meta.$flow.txt")
done

# ---- 2. stiffness, 3. system size: law shifts against the best-resolved run of the series
say "stiffness and size"
series_table() {  # series_table NAME REFERENCE_RUN RUN...
  local name=$1 refrun=$2; shift 2
  for r in "$@"; do
    local value flow
    flow=$(field "$r" 2) value=$(field "$r" 4)
    case $name:$r in height:base-* | width:base-*) value=1 ;; esac  # the small scale's own size
    "$build/ngf-accuracy" --params "$params" -r "$a/$refrun/profile.tsv" "$a/$r/profile.tsv" -o "$a/$r/accuracy-$name.tsv"
    row series "$name" "$r" "$value" "base-$flow" "$a/$r/accuracy-$name.tsv"  # cost relative to the small scale's defaults
  done
}
for flow in planar-V1 gravity-P1-V1; do
  series_table "kappa-$flow" "kappa-2e5-$flow" "base-$flow" "kappa-3e4-$flow" "kappa-1e5-$flow" "kappa-2e5-$flow"
done
series_table height height-2-planar-V1 height-0.5-planar-V1 base-planar-V1 height-2-planar-V1
series_table width width-2-planar-V1 width-0.5-planar-V1 base-planar-V1 width-2-planar-V1

# ---- wall-exclusion margin (analysis only): shifts against the widest margin
say "wall exclusion"
for flow in planar-V1 gravity-P1-V1; do
  r=base-$flow
  mkdir -p "$a/exclusion/$flow"
  for m in 6 4 3 2; do
    p=$a/exclusion/$flow/x-$m.tsv
    [ -s "$p" ] || "$build/ngf-average" -q --wall-exclusion "$m" "$a/$r/bins.h5" -o "$p"
    "$build/ngf-accuracy" --params "$params" -r "$a/exclusion/$flow/x-6.tsv" "$p" -o "$p.acc"
    row exclusion "$flow" "$m" "$p.acc"
  done
done

# ---- layer width and weighting (analysis only): against 0.25 d, cross-section (the paper's weighting)
say "layer width"
for flow in gravity-P1-V1 planar-V1; do
  r=base-$flow
  d=$out/runs/$r
  w=$a/layers/$flow
  mkdir -p "$w"
  for width in 0.25 0.5 1 2; do
    for weight in cross-section slab; do
      p=$w/w-$width-$weight.tsv
      if [ ! -s "$p" ]; then
        : > "$p.time"
        timed "$p.time" "$build/ngf-bin" -q --layer-width "$width" --weight "$weight" --meta "$d/meta.$flow.txt" \
          "$d/dump.$flow.txt.zst" -o "$w/w-$width-$weight.h5"
        timed "$p.time" "$build/ngf-average" -q "$w/w-$width-$weight.h5" -o "$p"
        rm -f "$w/w-$width-$weight.h5"
      fi
    done
  done
  for width in 0.25 0.5 1 2; do
    for weight in cross-section slab; do
      p=$w/w-$width-$weight.tsv
      "$build/ngf-accuracy" -r "$w/w-0.25-cross-section.tsv" "$p" -o "$p.acc"
      row layers "$flow" "$width" "$weight" "$p.time" "$p.acc"
    done
  done
done

# ---- PDE grid and method: error of g_pde against Newton on the finest grid, time from the solver's timer
say "pde"
pdeprof=$root/data-samples/profiles-small/chute-fv-60.profile.tsv
mkdir -p "$a/pde"
"$build/ngf-pde-solve" -q --params "$params" --refine 256 "$pdeprof" -o "$a/pde/reference.tsv"
for method in newton transient; do
  for k in 1 2 4 8 16 32 64; do
    reps=()
    for rep in 1 2 3 4 5; do
      "$build/ngf-pde-solve" -q --params "$params" --method "$method" --refine "$k" "$pdeprof" -o "$a/pde/$method-$k.$rep.tsv"
      reps+=("$a/pde/$method-$k.$rep.tsv")
    done
    "$build/ngf-accuracy" --fields fluidity_pde -r "$a/pde/reference.tsv" "${reps[0]}" -o "$a/pde/$method-$k.acc"
    row pde "$method" "$k" "$a/pde/$method-$k.acc" "${reps[@]}"
  done
done

# ---- stiffness where the pressure is high (issue 14): each kappa-highP run against the bundled kappa 1e4
# profile of its flow (same deck, seed and window), both through ngf-compare with the yardstick laws; the
# creeping core is the reference's
say "stiffness where the pressure is high"
for r in $(awk -F'\t' '!/^#/ && $3 == "kappa-highP" {print $1}' "$here/runs.tsv"); do
  flow=$(field "$r" 2)
  ref=$root/data-samples/profiles-small/$flow.profile.tsv
  "$build/ngf-compare" -q --params "$params" "$ref" -o "$a/$r/compare-reference.tsv"
  "$build/ngf-compare" -q --params "$params" "$a/$r/profile.tsv" -o "$a/$r/compare-stiff.tsv"
  row highp - "$flow" "$ref" "$a/$r/compare-reference.tsv" "$ref"
  row highp "$r" "$flow" "$a/$r/profile.tsv" "$a/$r/compare-stiff.tsv" "$ref"
done
mv "$plan.tmp" "$plan"

say "tables and report"
"$build/ngf-study" accuracy "$plan" --out-dir "$out"
cp "$here/accuracy-cost.gp" "$out/plot/"
(cd "$out/plot" && gnuplot accuracy-cost.gp) && cp "$out/plot/accuracy-cost.png" "$out/accuracy-cost.png"
say "done: $out/README.md"
