#!/usr/bin/env bash
# ctest annulus-study: studies/annulus/analyse.sh over the committed chains (data-samples/annulus), the profiles
# bundled into TMP (not the source tree), the comparison under the 20 long flows' fit and A (ngf-fit, ngf-compare's
# headline, as make demo makes them). Checks the physics of every run with sampled parts: the profile's balance
# check passed; LAMMPS's torque on each cylinder (r x F of its grains) equals the stress's 2 pi r^2 sigma_rt within
# three standard errors and 10 %, the outer's with the opposite sign; omega falls outwards by more than a decade;
# where the DEM's mu at the inner wall is above mu_s the yield radius lies inside the interval; and, per run, the
# numbers measured when the run was bundled (tests/data/annulus-expected.tsv), within the bounds given there, so
# that a change to the analysis that moves them fails.
#   tests/scripts/annulus-study.sh ROOT BUILD TMP
set -euo pipefail
root=$1 build=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp/bundle"
fail() { echo "annulus-study: $*"; exit 1; }
ls "$root"/data-samples/annulus/*/parts/part-*.bins.h5 > /dev/null 2>&1 || fail "no committed annulus chain with sampled parts"
profiles=$root/data-samples/profiles-long
"$build/ngf-fit" -q "$profiles"/*.profile.tsv -o "$tmp/parameters.tsv"
# A: the headline's A_all as make demo makes it (ngf-compare's best-fit A over the 20 flows)
"$build/ngf-compare" -q --params "$tmp/parameters.tsv" "$profiles"/*.profile.tsv -o "$tmp/summary.tsv" --headline "$tmp/headline.tsv"
ANNULUS_BUNDLE=$tmp/bundle "$root/studies/annulus/analyse.sh" "$build" "$tmp/parameters.tsv" "$tmp/headline.tsv" "$tmp/out" > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; fail "analyse.sh failed"; }
[ -s "$tmp/out/figures/annulus_omega.png" ] || fail "no figure"
col() { awk -F'\t' -v c="$1" '/^#flow_index/ {for (i = 1; i <= NF; i++) {h = $i; sub(/\[.*/, "", h); sub(/^#/, "", h); k[h] = i}; next} /^#/ {next}
        {print $k[c]}' "$tmp/out/annulus.tsv"; }
meta() { sed -n "s/^# $1 = //p" "$2"; }
n=0
for p in "$tmp"/bundle/*.profile.tsv; do
  id=$(basename "$p" .profile.tsv)
  [ "$(meta equilibrium_pass "$p")" = yes ] || fail "$id: the balance check did not pass ($(meta equilibrium_pass "$p"))"
  n=$((n + 1))
done
[ "$(col flow_index | wc -l)" -eq "$n" ] || fail "$(col flow_index | wc -l) rows for $n profiles"
paste <(col flow_index) <(col torque_per_length) <(col torque_inner_lammps) <(col torque_inner_lammps_se) <(col torque_outer_lammps) \
      <(col torque_outer_lammps_se) <(col mu_inner) <(col yield_in_interval) > "$tmp/rows.tsv"
mu_s=$(awk -F'\t' '$1 == "mu_s" {print $2}' "$tmp/parameters.tsv")
while IFS=$'\t' read -r i T ti tis to tos mui yin; do
  awk -v T="$T" -v a="$ti" -v s="$tis" 'BEGIN {d = a - T; if (d < 0) d = -d; exit !(d < 3 * s && d < 0.1 * (T < 0 ? -T : T))}' ||
    fail "flow $i: LAMMPS's torque on the inner cylinder $ti +- $tis N, the stress's $T N"
  awk -v T="$T" -v a="$to" -v s="$tos" 'BEGIN {d = a + T; if (d < 0) d = -d; exit !(d < 3 * s && d < 0.1 * (T < 0 ? -T : T))}' ||
    fail "flow $i: LAMMPS's torque on the outer cylinder $to +- $tos N, minus the stress's $T N"
  if awk -v m="$mui" -v s="$mu_s" 'BEGIN {exit !(m > s)}'; then [ "$yin" = 1 ] || fail "flow $i: mu $mui > mu_s at the inner wall, and no yield radius"; fi
done < "$tmp/rows.tsv"
# omega at the interval's ends, per flow (the shells table)
awk -F'\t' '/^#flow_index/ {for (i = 1; i <= NF; i++) {h = $i; sub(/\[.*/, "", h); sub(/^#/, "", h); k[h] = i}; next} /^#/ {next}
  {f = $k["flow_index"]; if (!(f in first)) first[f] = $k["omega_dem"]; last[f] = $k["omega_dem"]}
  END {for (f in first) if (!(first[f] > 10 * (last[f] < 0 ? -last[f] : last[f]))) {print "flow " f ": omega " first[f] " -> " last[f]; bad = 1}; exit bad}' \
  "$tmp/out/shells.tsv" > "$tmp/omega.err" || fail "omega does not fall by a decade: $(cat "$tmp/omega.err")"
# the numbers measured at bundling, per run (a run not listed is only checked as above)
flows=$(awk -F'\t' '/^# flow_[0-9]+ = / {sub(/^# flow_/, ""); split($0, a, " = "); split(a[2], b, " "); print a[1] "\t" b[1]}' "$tmp/out/annulus.tsv")
checked=0
while IFS=$'\t' read -r id column lo hi; do
  case $id in ''|'#'*) continue ;; esac
  i=$(awk -F'\t' -v f="$id" '$2 == f {print $1}' <<<"$flows")
  [ -n "$i" ] || continue
  v=$(paste <(col flow_index) <(col "$column") | awk -F'\t' -v i="$i" '$1 == i {print $2}')
  awk -v v="$v" -v a="$lo" -v b="$hi" 'BEGIN {exit !(v >= a && v <= b)}' || fail "$id: $column $v, outside the bundled run's [$lo, $hi]"
  checked=$((checked + 1))
done < "$root/tests/data/annulus-expected.tsv"
[ "$checked" -gt 0 ] || fail "no bundled run's numbers checked"
echo "annulus-study: $n runs; torques, balance, omega and yield radius as steady annular flow needs; $checked bundled numbers within their bounds"
