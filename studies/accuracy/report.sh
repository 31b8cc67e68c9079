#!/usr/bin/env bash
# The accuracy study's Markdown report from its tables: report.sh OUT > OUT/README.md
set -euo pipefail
out=$1
t=$out/tables
cpu_model=$(awk -F': ' '/^model name/ {print $2; exit}' /proc/cpuinfo)
lmp_version=$(awk '$1 == "lammps_version" {print $3; exit}' "$out"/runs/base-planar-V1/meta.planar-V1.txt)

# md TSV AWK-PROGRAM: rows of a table through an awk program that prints Markdown rows
md() { awk -F'\t' "!/^#/ { $2 }" "$1"; }

cat <<EOF
# Accuracy against cost: the measured study

Made by \`make accuracy-study\` (\`studies/accuracy/\`) on $(date -u +%Y-%m-%d), on $(nproc) cores of
"$cpu_model" with $(awk '/^MemTotal/ {printf "%.0f", $2 / 1048576}' /proc/meminfo) GiB, Debian's LAMMPS $lmp_version, one core per LAMMPS run
(12 runs, $(awk '{for (i = 1; i < NF; i++) if ($(i + 1) == "s" && $(i + 2) == "user,") s += $i} END {printf "%.0f", s}' "$out"/runs/*/time.txt) CPU seconds in all).

Every knob is varied alone about the \`small\` scale's defaults: 1926 grains (10 d × 6.25 d × ~20 d),
κ = kn/(P0 d) = 10⁴, layers 0.5 d, cross-section weighting, wall exclusion 4 d, 200 frames over a strain
of ~25. Two flows carry the study: \`planar-V1\` (homogeneous shear, μ(I) side) and \`gravity-P1-V1\`
(shear against gravity: Φ and I vary through the depth, the F(Φ) side). Accuracy is measured against
the best-resolved run of each series. Costs are CPU seconds: LAMMPS from each run's \`/usr/bin/time\`,
our tools from \`/usr/bin/time\`, the PDE solver from its own timer (\`solve_seconds\`, median of 5).

**Yardstick for the laws.** \`mu_law\` = ln(μ/μ(I)) and \`F_law\` = ln((g d/δv)/F(Φ)), averaged over a
profile's unflagged layers, with μ(I) and F(Φ) fitted to the 20 bundled small-scale profiles. A knob's
*shift* is the change of that mean residual from the reference run: the relative shift of μ(I) (or of
F(Φ), i.e. of g at given Φ and δv) that the knob causes at the flow's I and Φ. ± is the standard error
taken as if the layers' errors were fully correlated (they share the frames): an upper bound; were
they independent it would be ± divided by √layers. A shift beyond its ± is resolved for certain.

![accuracy against cost](accuracy-cost.png)

Each point is one setting; the y axis is the knob's figure for the error in g (the frames' relative
standard error; the stiffness and size shifts of F_law; the layer width's and PDE grid's RMS relative
difference in g). The reference run of each series has no point (its error is zero by definition).

## Frames: how many, how far apart
\`base-*\` runs write 1000 frames over the sampled window. *stride-s* keeps every s-th frame of the
same window; *first-N* keeps the first N frames (a shorter window: a shorter run). Reference: all
1000 frames. se: median over layers of the relative standard error (block averaging). N_eff =
N (se_naive/se)², se_naive the error with every frame its own block: N_eff ≈ N while frames are
independent; N_eff stops growing when they are not. (The strain criterion, 25 over the window, is scaled to each
window, so that every selection keeps the same layers.) LAMMPS cost: the stages before
sampling, the window's share of the sampled stage, and the dump cost of its frames (from the log).

| flow | selection | frames | interval (steps) | LAMMPS CPU s | tools CPU s | se Φ | se δv | se μ | se g | N_eff (g) | se g · √N | bias g |
|---|---|---|---|---|---|---|---|---|---|---|---|---|
$(md "$t/frames.tsv" 'printf "| %s | %s | %d | %d | %.0f | %.2f | %.2g | %.2g | %.2g | %.2g | %s | %s | %+.3f ± %.3f |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, sprintf("%.3f", $10 * sqrt($3)), $12, $13')

The block-averaged error follows 1/√N_eff, not 1/√N: while frames are independent (few, far apart)
N_eff ≈ N and se g · √N stays constant; once they are closer than the correlation time, more frames
of the same window add nothing (N_eff saturates, se g · √N grows). A longer window (first-N rows) is
what lowers the error, ∝ 1/√(window).

$(awk -F'\t' '!/^#/ && $2 ~ /^stride/ {n[$1]++; se[$1, n[$1]] = $10; fr[$1, n[$1]] = $3; ne[$1, n[$1]] = $11}
  END {for (f in n) printf "%s: se g %.3g with %d frames, %.3g with %d (×%.2f for ×%.0f fewer frames; independent frames would give ×%.2f); N_eff %s of %d.\n\n", f, se[f, 1], fr[f, 1], se[f, n[f]], fr[f, n[f]], se[f, n[f]] / se[f, 1], fr[f, 1] / fr[f, n[f]], sqrt(fr[f, 1] / fr[f, n[f]]), ne[f, 1], fr[f, 1]}' "$t/frames.tsv")

**Cheapest sampling for a target error in g** (from the rows above; the stages before sampling are
paid in every row):

| flow | target se g | cheapest selection | LAMMPS CPU s |
|---|---|---|---|
$(for target in 0.1 0.05 0.03 0.02; do awk -F'\t' -v tg="$target" '!/^#/ && $10 <= tg {c = $5 + $6; if (!($1 in best) || c < best[$1]) {best[$1] = c; sel[$1] = $2 " (" $3 " frames)"}}
  END {for (f in best) printf "| %s | %s | %s | %.0f |\n", f, tg, sel[f], best[f]}' "$t/frames.tsv"; done)

## Grain stiffness κ = kn/(P0 d)
Every step count scales with sqrt(κ/10⁴), so each stage covers the same physical time and strain:
the cost should grow as sqrt(κ). Reference: κ = 2·10⁵ (the paper's).

EOF
for flow in planar-V1 gravity-P1-V1; do
  echo "**$flow**: LAMMPS cost ∝ κ^$(awk -F'\t' '!/^#/ {x = log($3); y = log($5); n++; sx += x; sy += y; sxx += x * x; sxy += x * y}
    END {printf "%.2f", (n * sxy - sx * sy) / (n * sxx - sx * sx)}' "$t/kappa-$flow.tsv") (least squares over the four runs; sqrt would be 0.50)"
  echo
  echo "| κ | LAMMPS CPU s | cost ratio | sqrt(κ/10⁴) | layers | shift μ(I) | shift F(Φ) | bias Φ |"
  echo "|---|---|---|---|---|---|---|---|"
  md "$t/kappa-$flow.tsv" 'printf "| %s | %.0f | %.2f | %.2f | %d | %+.3f ± %.3f | %+.3f ± %.3f | %+.4f ± %.4f |\n", $3, $5, $6, sqrt($3 / 1e4), $7, $8, $9, $10, $11, $12, $13'
  echo
done
cat <<EOF
### Stiffness where the pressure is high (issue 14)
The chutes run at ~4-7 P0 and the gravity flows reach ~4 P0 at the bottom wall, so κ = 10⁴ at P0
leaves kn/(P d) at 1400-3000 there. Each flow at κ = 10⁴ (the bundled small profile: same deck, seed
and window) and at κ = 7·10⁴ (kn/(P d) ≥ 10⁴ in every layer), steps scaled by sqrt(κ/10⁴); laws fitted
on the 20 bundled profiles (\`stiffness-highP.sh\`). Core: the third of the non-wall layers with the
lowest shear rate at κ = 10⁴; dense: layers with Φs > 0.6; PDE: RMS |ln g_pde/g_op| over the
unflagged layers as ngf-compare reports it (end nodes included); micro: RMS |ln g_micro/g_op|.

| flow | κ | LAMMPS CPU s | min kn/(P d) | core layers | core Φs | dense layers | mean ln(g d/δv), dense | PDE RMS | micro RMS |
|---|---|---|---|---|---|---|---|---|---|
$(awk -F'\t' '!/^#/ {printf "| %s | %s | %s | %s | %s | %.4f ± %.4f | %s | %+.3f ± %.3f | %.3f (%s layers) | %.3f |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $12, $11, $13}' "$t/stiffness-highP.tsv")

## System size
Box height (grain count, and with it the gap: at the same V_f the shear rate halves as the gap
doubles) and box width (x), at the small scale's other settings. Reference: the largest of each. At
the same V_f a taller box shears more slowly, so Φ and μ differ through I: the law shifts, not bias Φ,
are the size effect there.

| series | value | flowing grains | LAMMPS CPU s | cost ratio | layers | shift μ(I) | shift F(Φ) | bias Φ |
|---|---|---|---|---|---|---|---|---|
$(for s in height width; do md "$t/$s.tsv" "printf \"| $s | %s× | %d | %.0f | %.2f | %d | %+.3f ± %.3f | %+.3f ± %.3f | %+.4f ± %.4f |\n\", \$3, \$4, \$5, \$6, \$7, \$8, \$9, \$10, \$11, \$12, \$13"; done)

## Wall-exclusion margin
Layers within the margin of a wall are flagged and left out (the paper excludes 4 d, our default).
Analysis only: no extra LAMMPS. Reference: 6 d.

| flow | margin (d) | layers | shift μ(I) | shift F(Φ) |
|---|---|---|---|---|
$(md "$t/exclusion.tsv" 'printf "| %s | %s | %d | %+.3f ± %.3f | %+.3f ± %.3f |\n", $1, $2, $3, $4, $5, $6, $7')

## Layer width and weighting
ngf-bin's layer width and its weighting of a grain into layers: cross-section (the paper: the area of
the grain's cut at the layer centre) or slab (the exact volume of the grain inside the layer).
Reference: 0.25 d, cross-section. se: median relative standard error; bias and RMS: relative
difference from the reference, interpolated onto each layer centre. The shear rate comes from
central differences over ±1 d at every width.

| flow | width (d) | weighting | tools CPU s | layers | se Φ | bias Φ | RMS Φ | se γ̇ | bias γ̇ | RMS γ̇ | RMS g |
|---|---|---|---|---|---|---|---|---|---|---|---|
$(md "$t/layers.tsv" 'printf "| %s | %s | %s | %.2f | %d | %.2g | %+.4f | %.4f | %.2g | %+.4f | %.4f | %.4f |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12')

## PDE grid and method
\`ngf-pde-solve --refine k\` on the bundled small-scale \`chute-fv-60\` profile (flowing at both walls,
creeping between), Newton and the semi-implicit transient to the same tolerance (1e-10 scaled residual).
Error: RMS and max relative difference of g_pde from Newton at k = 256, at each grid's nodes.

| method | k | nodes | solve s (median of 5) | iterations / steps | RMS error g | max error g |
|---|---|---|---|---|---|---|
$(md "$t/pde.tsv" 'printf "| %s | %s | %d | %.3g | %s | %.2g | %.2g |\n", $1, $2, $3, $4, $5, $6, $7')

## Extending the ranges
The ranges were chosen so that the LAMMPS runs fit in ~26 min on 2 cores (\`make -j2\`). To extend:
add rows to \`studies/accuracy/runs.tsv\` (any \`-var\` override of \`lammps-inputs/scale-small.lmp\`:
\`kappa\`, \`box_x_d\`/\`lattice_nx\`, \`lattice_nz\`, \`frames\`, \`strain_sample\`, ...; a \`kappa\` row scales
the step counts itself), add the run to the matching \`series_table\` line of \`analyse.sh\`, and run
\`make accuracy-study\` again: finished runs are kept. Full refits of μ(I) and F(Φ) per setting need
all 20 flows per setting (\`make reproduce SCALE=...\` with a scale file of that setting): ×20 the cost.
EOF
