#!/usr/bin/env bash
# The cell study's table (issue 30, section 1): each run of runs.tsv against its base, from their
# committed layer data (data-samples/cell-study/ID/parts, data-samples/long/FLOW/parts).
#   studies/cell/analyse.sh BUILD OUT          (make cell-study: BUILD=build, OUT=results/cell-study)
# Per run: its profile (ngf-average --check-equilibrium --min-strain 25 on the parts so far; a run still
# sampling is marked "interim" with its window), the flow's own numbers, and the 20-flow headline with
# the run's profile in place of its flow's long one (ngf-fit, ngf-compare --headline); then
# ngf-systematics of each run against its base (OUT/shifts.md). The flow's own numbers (OUT/flow.md):
# for a chute the densest unflagged Phi_s, the mean g d/dv of its unflagged layers at Phi_s >= 0.63,
# its best-fit A and PDE RMS (ngf-compare); for a planar flow its bulk point as ngf-fit's report lists it
# (I, Phi_s, g d/dv and its deficit below the 20-flow fit's F, the slow planar deficit).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:?usage: analyse.sh BUILD OUT}" && pwd) out=${2:?usage: analyse.sh BUILD OUT}
mkdir -p "$out/headlines"
out=$(cd "$out" && pwd)
# awkt [-v NAME=VALUE ...] PROGRAM FILE...: awk over our tables (table.awk first)
awkt() {
  local vars=()
  while [ "$1" = -v ]; do vars+=(-v "$2"); shift 2; done
  awk "${vars[@]}" -f "$root/lammps-inputs/table.awk" -f <(printf %s "$1") "${@:2}"
}
profiles=$root/data-samples/profiles-long

# headline NAME PROFILE FLOW: the 20 long profiles with PROFILE as FLOW's, fitted and compared
headline() {
  local name=$1 p=$2 flow=$3 dir=$out/$1
  [ -f "$profiles/$flow.profile.tsv" ] || { echo "analyse.sh: $flow is not one of the 20 long flows" >&2; exit 1; }
  mkdir -p "$dir/profiles"
  cp "$profiles"/*.profile.tsv "$dir/profiles/"
  cp "$p" "$dir/profiles/$flow.profile.tsv"
  "$build/ngf-fit" -q "$dir/profiles"/*.profile.tsv -o "$dir/parameters.tsv" --report "$dir/fit-report.md"
  "$build/ngf-compare" -q --params "$dir/parameters.tsv" "$dir/profiles"/*.profile.tsv -o "$dir/summary.tsv" \
    --headline "$out/headlines/$name.headline.tsv" --label "$name"
}
# the flow's own numbers, a Markdown row of flow.md (chutes, gravity flows) or planar.md (planar flows)
flow_row() {
  local name=$1 p=$2 dir=$3 state=$4 flow=$5
  if [[ $flow == planar-* ]]; then
    # its bulk point, from ngf-fit's table of the homogeneous planar flows' points
    local point
    point=$(awk -F' [|] ' -v f="$flow" '/^\| flow \| I \| Φs/ {t = 1; next} t && $1 == "| " f {print $2 " | " $3 " | " $4 " | " $6; exit}' "$dir/fit-report.md")
    # none: no layer has the strain (>= 25) yet, so the fit left the flow out
    [ -n "$point" ] || point="no layer reaches the strain 25 yet | | | "
    echo "| $name | $state | $(awkt 'END {printf "%.3g", window_dv0()}' "$p") | $point |" >> "$out/planar.md"
    return
  fi
  local own
  # (names unlike table.awk's own: it uses k, n, i and x)
  own=$(awkt '$col["flags"] == 0 {u++; phi = $col["packing_fraction_smoothed"]; if (phi > m) m = phi
                 if (phi >= 0.63) {cnt++; tot += $col["normalized_fluidity"]; tot2 += $col["normalized_fluidity"]^2}}
               END {d = cnt ? sprintf("%.3f ± %.3f (%d)", tot / cnt, (cnt > 1 ? sqrt((tot2 - tot * tot / cnt) / (cnt - 1) / cnt) : 0), cnt) : "no layer"
                    printf "%.3g | %d | %.4f | %s", window_dv0(), u, m, d}' "$p")
  local idx A rms summary=$dir/summary.tsv
  # the flow's index in the summary (its "flow_N = FLOW (family)" line), its best-fit A and PDE RMS
  idx=$(awkt -v f="$flow" 'END {for (key in meta) if (key ~ /^flow_[0-9]+$/ && index(meta[key], f " ") == 1) {sub(/^flow_/, "", key); print key}}' "$summary")
  [ -n "$idx" ] || { echo "analyse.sh: no $flow in $summary" >&2; exit 1; }
  A=$(awkt -v want="flow_${idx}_best_A" 'END {if (!(want in meta)) {print "none"; exit}; split(meta[want], a, / \+- /); printf "%.3f ± %.3f", a[1], a[2]}' "$summary")
  rms=$(awkt -v want="$idx" '$col["flow"] == want {printf "%.3f", $col["rms_ln_op_pde"]}' "$summary")
  echo "| $name | $state | $own | $A | $rms |" >> "$out/flow.md"
}

{
  echo "| run | state | window (d/V0) | unflagged layers | densest unflagged Φs | g·d/δv at Φs ≥ 0.63 (layers) | A of the flow | PDE RMS \|ln\| (A = 0.44) |"
  echo "|---|---|---|---|---|---|---|---|"
} > "$out/flow.md"
{
  echo "| run | state | window (d/V0) | I | Φs | g·d/δv | ln(g·d/δv / F fit) |"
  echo "|---|---|---|---|---|---|---|"
} > "$out/planar.md"
# the long bases the rows name, each once (long/FLOW: the long run, its bundled profile)
while read -r flow; do
  headline "long-$flow" "$profiles/$flow.profile.tsv" "$flow"
  flow_row "long/$flow (base)" "$profiles/$flow.profile.tsv" "$out/long-$flow" done "$flow"
done < <(awk -F'\t' '!/^#/ && $1 != "id" && $3 ~ /^long\// {sub(/^long\//, "", $3); print $3}' "$here/runs.tsv" | sort -u)
ids=()
flow_of() { awk -F'\t' -v i="$1" '$1 == i {print $2}' "$here/runs.tsv"; }
while IFS=$'\t' read -r id flow base factor args; do
  d=$root/data-samples/cell-study/$id
  table=$([[ $flow == planar-* ]] && echo planar.md || echo flow.md)
  [ -e "$d/parts/part-0001.bins.h5" ] || { echo "| $id | not sampled yet | | | | | | |" >> "$out/$table"; continue; }
  state=$([ -f "$d/.done" ] || grep -q '^CHAIN_DONE' "$d/log.lammps" 2> /dev/null && echo done || echo "interim ($(ls "$d"/parts/part-*.bins.h5 | wc -l) parts)")
  rc=0
  "$build/ngf-average" -q --check-equilibrium --min-strain 25 "$d"/parts/part-*.bins.h5 -o "$out/$id.profile.tsv" 2> "$out/$id.log" || rc=$?
  [ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat "$out/$id.log" >&2; exit 1; }
  headline "$id" "$out/$id.profile.tsv" "$flow"
  flow_row "$id" "$out/$id.profile.tsv" "$out/$id" "$state" "$flow"
  ids+=("$id")
done < <(awk -F'\t' '!/^#/ && $1 != "id"' "$here/runs.tsv")
# each run against the base it differs from in one factor, over the same window: a run still sampling
# is compared with its base cut to as many parts (the parts of both cover the same stretch of time:
# run.sh scales every step count with sqrt(kappa), so part k of each is the same span in d/V0)
dir_of() { [[ $1 == long/* ]] && echo "$root/data-samples/$1" || echo "$root/data-samples/cell-study/$1"; }
nparts() { ls "$1"/parts/part-*.bins.h5 2> /dev/null | wc -l; }
# cut NAME DIR N FLOW: the headline of DIR's first N parts, as NAME (and its flow row)
cut() {
  local name=$1 d=$2 n=$3 flow=$4 rc=0
  [ -f "$out/headlines/$name.headline.tsv" ] && return 0
  mapfile -t ps < <(ls "$d"/parts/part-*.bins.h5 | head -n "$n")
  "$build/ngf-average" -q --check-equilibrium --min-strain 25 "${ps[@]}" -o "$out/$name.profile.tsv" 2> "$out/$name.log" || rc=$?
  [ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat "$out/$name.log" >&2; exit 1; }
  headline "$name" "$out/$name.profile.tsv" "$flow"
  flow_row "$name" "$out/$name.profile.tsv" "$out/$name" "cut to $n parts" "$flow"
}
: > "$out/shifts.md"
for id in "${ids[@]}"; do
  base=$(awk -F'\t' -v i="$id" '$1 == i {print $3}' "$here/runs.tsv")
  flow=$(flow_of "$id")
  b=$([[ $base == long/* ]] && echo "long-${base#long/}" || echo "$base")
  [ -f "$out/headlines/$b.headline.tsv" ] || { echo "## $id: its base $b has no data yet" >> "$out/shifts.md"; continue; }
  nr=$(nparts "$(dir_of "$id")") nb=$(nparts "$(dir_of "$base")")
  n=$((nr < nb ? nr : nb))
  left=$b right=$id
  if [ "$nb" -gt "$n" ]; then left=$b@$n; cut "$left" "$(dir_of "$base")" "$n" "$flow"; fi
  if [ "$nr" -gt "$n" ]; then right=$id@$n; cut "$right" "$(dir_of "$id")" "$n" "$flow"; fi
  { echo "## $id against $b, both over their first $n parts"; echo
    "$build/ngf-systematics" -q "$out/headlines/$left.headline.tsv" "$out/headlines/$right.headline.tsv" -o "$out/$id.shifts.tsv" --report -
    echo; } >> "$out/shifts.md"
done
# the verdict per quantity (OUT/verdicts.md): each run's shift from its base over the same parts.
# The flow's own numbers (its best-fit A; its unflagged layers at Phi_s >= 0.63; a planar flow's bulk
# point) come from two independent runs: the error of the shift is sqrt(se_run^2 + se_base^2). The 20-flow
# numbers (F's zero, A per family, the offset) differ in one flow of 20: the noise of their shift is at
# most sqrt(2) se_base (that flow's share of se_base is below se_base on either side), the error given.
# A shift of 2 errors or more is resolved.
hv() { awkt -v q="$2" '$col["parameter"] == q {print $col["value"], $col["standard_error"]}' "$1"; }
own_A() {  # SUMMARY FLOW: the flow's best-fit A and its error
  awkt -v f="$2" 'END {for (key in meta) if (key ~ /^flow_[0-9]+$/ && index(meta[key], f " ") == 1) {sub(/^flow_/, "", key)
                       split(meta["flow_" key "_best_A"], a, / \+- /); print a[1], a[2]}}' "$1"
}
own_dense() {  # PROFILE: the mean g d/dv of the unflagged layers at Phi_s >= 0.63 and its error ("none": no layer)
  awkt '$col["flags"] == 0 && $col["packing_fraction_smoothed"] >= 0.63 {c++; t += $col["normalized_fluidity"]; t2 += $col["normalized_fluidity"]^2}
        END {if (!c) print "none"; else printf "%.6g %.6g\n", t / c, (c > 1 ? sqrt((t2 - t * t / c) / (c - 1) / c) : 0)}' "$1"
}
own_densest() { awkt '$col["flags"] == 0 && $col["packing_fraction_smoothed"] > m {m = $col["packing_fraction_smoothed"]} END {printf "%.6g 0\n", m}' "$1"; }
bulk() {  # FIT-REPORT FLOW COLUMN: the bulk point's g d/dv (column 4) or its ln deficit below F (column 6, its
          # error that of ln(g d/dv): F's own is common to both sides), with error
  awk -F' [|] ' -v f="$2" -v c="$3" '/^\| flow \| I \| Φs/ {t = 1; next} t && $1 == "| " f {
    split($4, g, / ± /); x = $c; gsub(/ \(.*/, "", x); split(x, a, / ± /)
    print a[1], (c == 4 ? g[2] : g[2] / g[1]); exit}' "$1"
}
{
  echo "| run (the one change) | parts | quantity | base | run | shift ± error | verdict |"
  echo "|---|---|---|---|---|---|---|"
} > "$out/verdicts.md"
for id in "${ids[@]}"; do
  base=$(awk -F'\t' -v i="$id" '$1 == i {print $3}' "$here/runs.tsv")
  factor=$(awk -F'\t' -v i="$id" '$1 == i {print $4}' "$here/runs.tsv")
  flow=$(flow_of "$id")
  b=$([[ $base == long/* ]] && echo "long-${base#long/}" || echo "$base")
  [ -f "$out/headlines/$b.headline.tsv" ] || continue
  nr=$(nparts "$(dir_of "$id")") nb=$(nparts "$(dir_of "$base")")
  n=$((nr < nb ? nr : nb))
  left=$b right=$id
  [ "$nb" -gt "$n" ] && left=$b@$n
  [ "$nr" -gt "$n" ] && right=$id@$n
  # row QUANTITY "value se" (base) "value se" (run) KIND: own (independent runs) or shared (one flow of 20)
  row() {
    [ "$2" != none ] && [ "$3" != none ] && [ -n "$2" ] && [ -n "$3" ] ||
      { fmt() { [ "$1" = none ] || [ -z "$1" ] && echo "no layer" || awk -v x="$1" 'BEGIN {split(x, a, " "); printf "%.4g ± %.2g", a[1], a[2]}'; }
        echo "| $id ($factor) | $n | $1 | $(fmt "$2") | $(fmt "$3") | | not measured on both |" >> "$out/verdicts.md"; return; }
    read -r vb eb <<<"$2"; read -r vr er <<<"$3"
    awk -v l="$id ($factor)" -v n="$n" -v q="$1" -v vb="$vb" -v eb="$eb" -v vr="$vr" -v er="$er" -v k="$4" 'BEGIN {
      d = vr - vb; e = (k == "own" ? sqrt(eb * eb + er * er) : sqrt(2) * eb)
      v = (e > 0 ? (d * d >= 4 * e * e ? sprintf("**resolved** (%+.1f σ)", d / e) : sprintf("no resolved shift (%+.1f σ)", d / e)) : "no error: the shift alone")
      printf "| %s | %s | %s | %.4g ± %.2g | %.4g ± %.2g | %+.3g ± %.2g | %s |\n", l, n, q, vb, eb, vr, er, d, e, v}' >> "$out/verdicts.md"
  }
  if [[ $flow == planar-* ]]; then
    row "the flow's bulk g·d/δv" "$(bulk "$out/$left/fit-report.md" "$flow" 4)" "$(bulk "$out/$right/fit-report.md" "$flow" 4)" own
    row "its ln deficit below F (fit)" "$(bulk "$out/$left/fit-report.md" "$flow" 6)" "$(bulk "$out/$right/fit-report.md" "$flow" 6)" own
  else
    row "the flow's own A" "$(own_A "$out/$left/summary.tsv" "$flow")" "$(own_A "$out/$right/summary.tsv" "$flow")" own
    # (each side's profile as its headline used it)
    pl=$out/$left/profiles/$flow.profile.tsv pr=$out/$right/profiles/$flow.profile.tsv
    row "the flow's g·d/δv at Φs ≥ 0.63" "$(own_dense "$pl")" "$(own_dense "$pr")" own
    row "the flow's densest unflagged Φs" "$(own_densest "$pl")" "$(own_densest "$pr")" own
  fi
  for q in F_zero_phi:"F's fitted zero (20 flows)" A_chute:"A, chutes (20 flows)" A_gravity:"A, gravity flows (20 flows)" \
           F_offset_gravity_vs_chute_window:"gravity − chute offset at Φs 0.57–0.59" pde_rms_all:"PDE RMS, all (20 flows)"; do
    row "${q#*:}" "$(hv "$out/headlines/$left.headline.tsv" "${q%%:*}")" "$(hv "$out/headlines/$right.headline.tsv" "${q%%:*}")" shared
  done
done
echo "cell-study: $out/flow.md, $out/planar.md, $out/shifts.md, $out/verdicts.md" >&2
