#!/usr/bin/env bash
# Where the long runs stand against issue 14's targets, measured by our own tools.
#   scripts/long-status.sh BUILD_DIR OUTDIR [LONG_ROOT [SMALL_PROFILES]]
# Per flow of lammps-inputs/flows.tsv: the finished long chain's profile (ngf-average --check-equilibrium
# --min-strain 25 over its parts' layer data), else the bundled small-scale profile; then ngf-fit on the
# 20 (OUTDIR/parameters.tsv, fit-report.md, collapse.tsv) and a Markdown report on stdout: per flow the
# window, the unflagged layers, their span, lowest I and highest Phi_s, the equilibrium check, the drift
# of Phi_s between the window's halves (ngf-average's steadiness check); per family, what the long
# chains cost (their ledgers) and gained over the small-scale profiles; then each target of the issue
# with its number and met / not yet, and F's zero also fitted on each half of the long windows
# (OUTDIR/halves). Exit 0 whatever the targets say (it is a report; the numbers are the point).
set -euo pipefail
build=$(cd "$1" && pwd) out=$2 root=${3:-data-samples/long} small=${4:-data-samples/profiles-small}
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
flows=$(awk -F'\t' '!/^#/ && $1 != "name" {print $1}' "$here/lammps-inputs/flows.tsv")
profiles=()
for f in $flows; do
  p="$out/$f.profile.tsv"
  if [ -f "$root/$f/.done" ]; then
    # exit 3: the equilibrium check failed, which the profile records (equilibrium_pass) and ngf-fit reads
    "$build/ngf-average" -q --check-equilibrium --min-strain 25 "$root/$f"/parts/part-*.bins.h5 -o "$p" \
      2> "$out/$f.equilibrium.txt" || [ $? -eq 3 ] || { cat "$out/$f.equilibrium.txt" >&2; exit 1; }
    echo long > "$out/$f.source"
  else
    cp "$small/$f.profile.tsv" "$p"
    echo small > "$out/$f.source"
  fi
  profiles+=("$p")
done
"$build/ngf-fit" -q --grain-size paper "${profiles[@]}" -o "$out/parameters.tsv" --report "$out/fit-report.md" \
  --collapse-data "$out/collapse.tsv"

# the same fit on each half of the long chains' windows (strain rule halved with the window, so about the
# same layers pass; small-scale profiles whole in both): how far F's zero moves while the creeping zones age
halves=("$out/halves/first" "$out/halves/second")
mkdir -p "${halves[@]}"
for f in $flows; do
  p="$out/$f.profile.tsv"
  if [ "$(cat "$out/$f.source")" = long ]; then
    n=$(awk -f "$here/lammps-inputs/table.awk" -f <(printf %s 'END {print meta["averaged_first_frame"] + meta["averaged_frames"]}') "$p")
    for h in 0 1; do
      range=$([ $h = 0 ] && echo "0:$((n / 2))" || echo "$((n / 2)):$n")
      "$build/ngf-average" -q --min-strain 12.5 --frames "$range" "$root/$f"/parts/part-*.bins.h5 -o "${halves[$h]}/$f.profile.tsv"
    done
  else
    cp "$p" "${halves[0]}/" && cp "$p" "${halves[1]}/"
  fi
done
for h in "${halves[@]}"; do
  "$build/ngf-fit" -q --grain-size paper "$h"/*.profile.tsv -o "$h/parameters.tsv" --report "$h/fit-report.md"
done

# one row per flow (table.awk reads the profile's metadata and its column header by name)
row_awk='
  $col["flags"] == 0 {
    u++; z = $col["z_over_d"]; I = $col["inertial_number"]; phi = $col["packing_fraction_smoothed"]
    if (u == 1 || z < zlo) zlo = z; if (u == 1 || z > zhi) zhi = z
    if (u == 1 || I < Imin) Imin = I; if (u == 1 || phi > phimax) phimax = phi
  }
  END {
    span = u ? zhi - zlo + meta["layer_width_d"] : 0
    eq = meta["equilibrium_pass"] == "yes" ? "passes" : "fails"
    # ngf-average steadiness check on Phi_s: unflagged layers shifted > 3 sigma between the halves, and
    # the mean shift of the creeping zone (profiles made before the check have none)
    # (each line: "resolved R of N (E by chance), mean shift S, largest ...")
    st = "-"
    if ("steadiness_packing_fraction_smoothed" in meta) {
      split(meta["steadiness_packing_fraction_smoothed"], a, /[ ,]+/); st = a[2] " of " a[4]
      split(meta["steadiness_creeping_packing_fraction_smoothed"], c, /[ ,]+/)
      if (c[4] > 0) st = st sprintf("; creeping %+.4f (%d of %d)", c[10], c[2], c[4])
    }
    printf "%s\t%s\t%s\t%.3g\t%d\t%.3g\t%s\t%s\t%s (zz %.1f %%, xz %.1f %%)\t%s\n", meta["flow"], meta["family"], meta["kappa"],
      window_dv0(), u, span, u ? sprintf("%.2g", Imin) : "-", u ? sprintf("%.3f", phimax) : "-", eq,
      100 * meta["equilibrium_zz_rms_rel"], 100 * meta["equilibrium_xz_rms_rel"], st
  }'
rows=$(for f in $flows; do printf '%s\t' "$(cat "$out/$f.source")"; awk -f "$here/lammps-inputs/table.awk" -f <(printf %s "$row_awk") "$out/$f.profile.tsv"; done)

echo "| flow | scale | κ | window (d/V0) | unflagged layers | unflagged span (d) | lowest I | highest Φs | equilibrium (RMS) | Φs drift: unflagged layers > 3σ; creeping zone's mean shift |"
echo "|---|---|---|---|---|---|---|---|---|---|"
awk -F'\t' '{printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $2, $1, $4, $5, $6, $7, $8, $9, $10, $11}' <<<"$rows"

# what the long scale buys per family: the long chains' CPU (their ledgers) against what their
# profiles gain over the same flows' small-scale ones (the small profile's row made as the rows above)
buys=$(for f in $flows; do
  [ "$(cat "$out/$f.source")" = long ] || continue
  cpu=$(awk -F'\t' '!/^#/ {c += $10} END {printf "%.4f", c / 3600}' "$root/$f/ledger.tsv")
  printf '%s\t%s\t%s\n' "$cpu" "$(awk -f "$here/lammps-inputs/table.awk" -f <(printf %s "$row_awk") "$small/$f.profile.tsv")" \
    "$(awk -F'\t' -v f="$f" '$2 == f' <<<"$rows")"
done)
echo
echo "What the long scale buys (the long chains against the same flows at the small scale; CPU from their ledgers):"
echo
echo "| family | long flows | CPU h | window (d/V0), small → long | unflagged layers, small → long | lowest unflagged I | highest unflagged Φs |"
echo "|---|---|---|---|---|---|---|"
# fields: 1 cpu; the small row 2-11 (3 family, 5 window, 6 layers, 8 lowest I, 9 highest Phi_s: "-" without
# unflagged layers); the long row 12-22 (its scale first: 16 window, 17 layers, 19 lowest I, 20 highest Phi_s)
awk -F'\t' '{f = $3; n[f]++; cpu[f] += $1; ls[f] += $6; ll[f] += $17; ct += $1
    if ($8 != "-" && (!(f in Is) || $8 < Is[f])) Is[f] = $8; if ($19 != "-" && (!(f in Il) || $19 < Il[f])) Il[f] = $19
    if ($9 != "-" && $9 > Ps[f]) Ps[f] = $9; if ($20 != "-" && $20 > Pl[f]) Pl[f] = $20
    if (!(f in ws) || $5 < ws[f]) ws[f] = $5; if ($5 > Ws[f]) Ws[f] = $5
    if (!(f in wl) || $16 < wl[f]) wl[f] = $16; if ($16 > Wl[f]) Wl[f] = $16}
  function range(a, b) { return sprintf("%.3g", a) == sprintf("%.3g", b) ? sprintf("%.3g", a) : sprintf("%.3g–%.3g", a, b) }
  END {for (f in n) printf "| %s | %d | %.2f | %s → %s | %d → %d | %.2g → %.2g | %.3f → %.3f |\n", f, n[f], cpu[f],
         range(ws[f], Ws[f]), range(wl[f], Wl[f]), ls[f], ll[f], Is[f], Il[f], Ps[f], Pl[f]
       printf "~| all | %d | %.2f | | | | |\n", NR, ct}' <<<"$buys" | LC_ALL=C sort | sed 's/^~//'
# the targets
param() { awk -F'\t' -v k="$1" '$1 == k {print $2, $3}' "$out/parameters.tsv"; }
met() { if [ "${1:-0}" = 1 ]; then echo "met"; else echo "not yet"; fi; }
echo
echo "Targets (issue 14), from the profiles above and \`ngf-fit\` on them ($(grep -c . <<<"$(awk -F'\t' '$1 == "long"' <<<"$rows")") of 20 flows long):"
read -r n_without names_without < <(awk -F'\t' '$6 == 0 {n++; s = s (s ? ", " : "") $2} END {print n + 0, (s ? s : "none")}' <<<"$rows")
echo "- every flow has unflagged layers: $n_without without ($names_without): $(met $([ "$n_without" = 0 ] && echo 1))"
awk -F'\t' '$3 == "chute" {ok = ($6 >= 26 && $8 != "-" && $8 + 0 <= 1.5e-3); all = all && ok; n++
  printf "- %s: %d unflagged layers (>= 26), lowest I %s (<= 1.5e-3): %s\n", $2, $6, $8, ok ? "met" : "not yet"}' <<<"$rows"
awk -F'\t' '$3 == "gravity" {ok = ($7 + 0 >= 6); if ($8 != "-" && (lo == "" || $8 + 0 < lo)) lo = $8 + 0
  printf "- %s: unflagged span %s d (>= 6): %s\n", $2, $7, ok ? "met" : "not yet"}
  END {printf "- the gravity family'"'"'s lowest unflagged I: %s (<= 2e-3): %s\n", lo, (lo != "" && lo <= 2e-3) ? "met" : "not yet"}' <<<"$rows"
read -r n_dense n_dense_slow < <(awk -f "$here/lammps-inputs/table.awk" -f <(printf %s '
  $col["packing_fraction_smoothed"] >= 0.625 {d++; if ($col["normalized_fluidity"] <= 0.3) s++}
  END {print d + 0, s + 0}') "$out/collapse.tsv")
echo "- F(Φ) points with Φs ≥ 0.625: $n_dense, of them with g·d/δv ≤ 0.3: $n_dense_slow (>= 5): $(met $([ "$n_dense_slow" -ge 5 ] && echo 1))"
read -r zero zero_se < <(param F_zero_phi)
read -r beyond _ < <(param F_zero_beyond_data); read -r densest _ < <(param F_densest_phi)
read -r at_densest at_densest_se < <(param F_at_densest_phi)
if [ "${beyond%%.*}" = 1 ]; then  # a zero beyond the densest point is extrapolated: a bound, not a measurement
  printf -- "- F = 0 at Φ = %.4f ± %.4f, the fit's extrapolation beyond the data: the densest unflagged Φs is %.4f, where g·d/δv is still %.3f ± %.3f, so the zero is a bound (> %.4f), not a measurement (the paper's curve: 0.6272)\n" \
    "$zero" "$zero_se" "$densest" "$at_densest" "$at_densest_se" "$densest"
else
  printf -- "- F = 0 at Φ = %.4f ± %.4f, inside the data (the paper's curve: 0.6272)\n" "$zero" "$zero_se"
fi
half_zero() {  # F's zero and its error from a half's fit (and whether w ended at its bound 0: a corner)
  awk -F'\t' '$1 == "F_zero_phi" {printf "%.4f ± %.4f", $2, $3}' "$1/parameters.tsv"
  ! grep -q '^# F_w_bound' "$1/parameters.tsv" || printf " (w at its bound 0: a corner)"
}
echo "- F = 0 from each half of the long windows: $(half_zero "${halves[0]}") (first), $(half_zero "${halves[1]}") (second)"
read -r b b_se < <(param b); read -r mus mus_se < <(param mu_s); read -r mu2 mu2_se < <(param mu_2)
printf -- "- μ(I): μs = %.4f ± %.4f (0.3704), μ2 = %.3f ± %.3f (0.95), b = %.3f ± %.3f (1.041): |b − 1.041| = %.3f %s\n" \
  "$mus" "$mus_se" "$mu2" "$mu2_se" "$b" "$b_se" "$(awk -v b="$b" 'BEGIN {d = b - 1.041; print (d < 0 ? -d : d)}')" \
  "$(awk -v b="$b" 'BEGIN {d = b - 1.041; print ((d < 0 ? -d : d) <= 0.1 ? "(within 0.1)" : "(more than 0.1: see the b measurement)")}')"
# b without the form (ngf-fit: the weighted line through the mu(I) points with I <= 0.015)
read -r slope slope_se < <(param mu_small_I_slope)
if [ -n "${slope:-}" ]; then
  printf -- "- b measured without the form, the slope of μ(I) through the %s: %.2f ± %.2f (1.041)\n" \
    "$(awk -F' = ' '$1 == "# mu_small_I_points" {print $2}' "$out/parameters.tsv") points" "$slope" "$slope_se"
else
  echo "- b measured without the form: fewer than 3 μ(I) points with I <= 0.015"
fi
echo
echo "(\`$out/fit-report.md\` has the fits, each μ(I) point against the fit and the paper, and which points each fit left out and why.)"
