#!/usr/bin/env bash
# Stiffness where the pressure is high (issue 14): each flow at kappa = 1e4 (the bundled small-scale
# profile: same deck, seed and window) against a kappa that keeps kn/(P d) >= 1e4 in every layer
# (runs.tsv, series kappa-highP: the small scale with every step count scaled by sqrt(kappa/1e4), so
# the same physical window). Per flow: the lowest kn/(P d) outside the wall exclusion, the mean smoothed
# Phi of the creeping core (the third of the non-wall layers with the lowest shear rate in the kappa =
# 1e4 run, matched by height), the mean ln(g d/dv) over the layers with Phi_s > 0.6, and the PDE's RMS
# |ln(g_pde/g_op)| (ngf-compare, the laws fitted on the 20 bundled profiles). Shifts carry the
# standard error of the difference (layer errors combined as fully correlated within a run, an upper
# bound). Usage: stiffness-highP.sh OUT BUILD   (OUT: the study's output directory)
set -euo pipefail
out=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
a=$out/analysis/stiffness-highP
mkdir -p "$a" "$out/tables"
params=$a/parameters.tsv
[ -s "$params" ] || "$build/ngf-fit" -q "$root"/data-samples/profiles-small/*.profile.tsv -o "$params"
table=$out/tables/stiffness-highP.tsv
printf "#flow\tkappa\tlammps_cpu_s\tmin_kn_over_Pd\tcore_layers\tcore_phi\tcore_phi_se\tdense_layers\tdense_ln_gnorm\tdense_ln_gnorm_se\tpde_layers\tpde_rms_ln\tmicro_rms_ln\n" > "$table"

# per profile: kappa min kn/(P d), core Phi (+-), dense ln(g d/dv) (+-); CORE_Z: the core's z/d list
stats() {  # stats PROFILE CORE_Z_FILE
  awk -v corefile="$2" -f "$root/lammps-inputs/table.awk" -f <(printf %s '
    BEGIN {while ((getline l < corefile) > 0) core[l] = 1}
    flagged($col["flags"], FLAG_WALL) {next}
    {
      p = $col["pressure"]; if (p < 0) p = -p
      if (p > 0) {r = meta["kn_N_per_m"] / (p * meta["d_m"]); if (minr == "" || r < minr) minr = r}
      z = sprintf("%.2f", $col["z_over_d"])
      if (z in core) {nc++; sp += $col["packing_fraction_smoothed"]; ep += $col["packing_fraction_smoothed_se"]}
      if ($col["packing_fraction_smoothed"] > 0.6 && $col["normalized_fluidity"] > 0) {
        nd++; sg += log($col["normalized_fluidity"]); eg += $col["normalized_fluidity_se"] / $col["normalized_fluidity"]}
    }
    END {printf "%s\t%.0f\t%d\t%.5f\t%.5f\t%d\t%.4f\t%.4f\n", meta["kappa"], minr, nc, nc ? sp / nc : 0, nc ? ep / nc : 0,
         nd, nd ? sg / nd : 0, nd ? eg / nd : 0}') "$1"
}
cpu() { awk '{for (i = 1; i < NF; i++) if ($(i + 1) == "s" && ($(i + 2) == "user," || $(i + 2) == "sys")) s += $i} END {printf "%.0f", s}' "$1"; }

for r in $(awk -F'\t' '!/^#/ && $3 == "kappa-highP" {print $1}' "$here/runs.tsv"); do
  flow=$(awk -F'\t' -v i="$r" '$1 == i {print $2}' "$here/runs.tsv")
  d=$out/runs/$r
  [ -f "$d/.done" ] || { echo "stiffness-highP: run $r missing (make -C studies/accuracy runs)" >&2; exit 1; }
  mkdir -p "$a/$r"
  ref=$root/data-samples/profiles-small/$flow.profile.tsv
  p=$a/$r/profile.tsv
  if [ ! -s "$p" ]; then
    "$build/ngf-bin" -q --meta "$d/meta.$flow.txt" "$d/dump.$flow.txt.zst" -o "$a/$r/bins.h5"
    "$build/ngf-average" -q "$a/$r/bins.h5" -o "$p"
  fi
  # the creeping core: the third of the reference's non-wall layers with the lowest shear rate
  awk -f "$root/lammps-inputs/table.awk" -f <(printf %s '
    !flagged($col["flags"], FLAG_WALL) {printf "%.2f\t%s\n", $col["z_over_d"], $col["shear_rate"]}') "$ref" |
    sort -t$'\t' -k2,2g | awk -F'\t' '{z[NR] = $1} END {for (i = 1; i <= int(NR / 3); i++) print z[i]}' > "$a/$r/core.txt"
  for which in reference stiff; do
    prof=$([ $which = reference ] && echo "$ref" || echo "$p")
    "$build/ngf-compare" -q --params "$params" "$prof" -o "$a/$r/compare-$which.tsv"
    cmp=$(awk -F'\t' '!/^#/ {print $3 "\t" $4 "\t" $6; exit}' "$a/$r/compare-$which.tsv")
    c=$([ $which = reference ] && echo NA || cpu "$d/time.txt")
    IFS=$'\t' read -r kappa minr nc cphi cphise nd dg dgse < <(stats "$prof" "$a/$r/core.txt")
    printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$flow" "$kappa" "$c" "$minr" "$nc" "$cphi" "$cphise" "$nd" "$dg" "$dgse" "$cmp" >> "$table"
  done
done
cat "$table"
