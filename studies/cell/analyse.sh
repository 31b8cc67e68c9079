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
# the numbers of one flow, each read in one place (flow.md and planar.md print them, verdicts.md compares
# them):
# dense_stats PROFILE: its window (d/V0), unflagged layers, densest unflagged Phi_s, and the mean g d/dv of
# its unflagged layers at Phi_s >= 0.63 with its error and count (mean "none" when there is none)
dense_stats() {
  # (names unlike table.awk's own: it uses k, n, i and x)
  awkt '$col["flags"] == 0 {u++; phi = $col["packing_fraction_smoothed"]; if (phi > m) m = phi
          if (phi >= 0.63) {cnt++; tot += $col["normalized_fluidity"]; tot2 += $col["normalized_fluidity"]^2}}
        END {printf "%.6g %d %.6g ", window_dv0(), u, m
             if (!cnt) print "none 0 0"; else printf "%.6g %.6g %d\n", tot / cnt, (cnt > 1 ? sqrt((tot2 - tot * tot / cnt) / (cnt - 1) / cnt) : 0), cnt}' "$1"
}
# flow_index SUMMARY FLOW: the flow's index in an ngf-compare summary (its "flow_N = FLOW (family)" line)
flow_index() {
  awkt -v f="$2" 'END {for (key in meta) if (key ~ /^flow_[0-9]+$/ && index(meta[key], f " ") == 1) {sub(/^flow_/, "", key); print key}}' "$1"
}
# best_A SUMMARY FLOW: the flow's best-fit A and its error ("none" where it has none)
best_A() {
  awkt -v want="flow_$(flow_index "$1" "$2")_best_A" 'END {if (!(want in meta)) {print "none"; exit}; split(meta[want], a, / \+- /); print a[1], a[2]}' "$1"
}
# bulk_point FIT-REPORT FLOW: a planar flow's bulk point in ngf-fit's table of the homogeneous planar flows'
# points, its cells I | Phi_s | g d/dv ± se | F fit | ln(g d/dv / F fit) (sigma) (nothing: the fit left it out)
bulk_point() { awk -F' [|] ' -v f="$2" '/^\| flow \| I \| Φs/ {t = 1; next} t && $1 == "| " f {print $2 "|" $3 "|" $4 "|" $5 "|" $6; exit}' "$1"; }

# the flow's own numbers, a Markdown row of flow.md (chutes, gravity flows) or planar.md (planar flows)
flow_row() {
  local name=$1 p=$2 dir=$3 state=$4 flow=$5
  if [[ $flow == planar-* ]]; then
    local point
    point=$(bulk_point "$dir/fit-report.md" "$flow" | awk -F'|' '{print $1 " | " $2 " | " $3 " | " $5}')
    # none: no layer has the strain (>= 25) yet, so the fit left the flow out
    [ -n "$point" ] || point="no layer reaches the strain 25 yet | | | "
    echo "| $name | $state | $(awkt 'END {printf "%.3g", window_dv0()}' "$p") | $point |" >> "$out/planar.md"
    return
  fi
  local w u m g e c A rms summary=$dir/summary.tsv
  read -r w u m g e c < <(dense_stats "$p")
  [ -n "$(flow_index "$summary" "$flow")" ] || { echo "analyse.sh: no $flow in $summary" >&2; exit 1; }
  A=$(best_A "$summary" "$flow" | awk '$1 == "none" {print; next} {printf "%.3f ± %.3f", $1, $2}')
  rms=$(awkt -v want="$(flow_index "$summary" "$flow")" '$col["flow"] == want {printf "%.3f", $col["rms_ln_op_pde"]}' "$summary")
  echo "| $name | $state | $(printf '%.3g' "$w") | $u | $(printf '%.4f' "$m") | $([ "$g" = none ] && echo "no layer" || printf '%.3f ± %.3f (%d)' "$g" "$e" "$c") | $A | $rms |" >> "$out/flow.md"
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
  # (a cut made by an earlier call, of the same committed parts, is kept; its row is written all the same)
  if [ ! -f "$out/headlines/$name.headline.tsv" ]; then
    mapfile -t ps < <(ls "$d"/parts/part-*.bins.h5 | head -n "$n")
    "$build/ngf-average" -q --check-equilibrium --min-strain 25 "${ps[@]}" -o "$out/$name.profile.tsv" 2> "$out/$name.log" || rc=$?
    [ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat "$out/$name.log" >&2; exit 1; }
    headline "$name" "$out/$name.profile.tsv" "$flow"
  fi
  flow_row "$name" "$out/$name.profile.tsv" "$out/$name" "cut to $n parts" "$flow"
}
# verdicts.md, the verdict per quantity: each run's shift from its base over the same parts. The flow's own
# numbers (its best-fit A; its unflagged layers at Phi_s >= 0.63; a planar flow's bulk point) come from two
# independent runs: the error of the shift is sqrt(se_run^2 + se_base^2). The 20-flow numbers (F's zero, A
# per family, the offset) differ in one flow of 20: the noise of their shift is at most sqrt(2) se_base
# (that flow's share of se_base is below se_base on either side), the error given. A shift of 2 errors or
# more is resolved. The errors are statistical: both sides are analysed with the baseline's choices, and
# how the shift moves over the analysis variants (make systematics does it for the 20 flows) is not in them.
hv() { awkt -v q="$2" '$col["parameter"] == q {print $col["value"], $col["standard_error"]}' "$1"; }
# verdict ID FACTOR N QUANTITY "value se" (base) "value se" (run) KIND: own (independent runs) or shared
verdict() {
  local id=$1 factor=$2 n=$3 q=$4 base=$5 run=$6 kind=$7
  if [ -z "$base" ] || [ -z "$run" ] || [ "${base%% *}" = none ] || [ "${run%% *}" = none ]; then
    fmt() { [ -z "$1" ] || [ "${1%% *}" = none ] && echo "no layer" || awk -v x="$1" 'BEGIN {split(x, a, " "); printf "%.4g ± %.2g", a[1], a[2]}'; }
    echo "| $id ($factor) | $n | $q | $(fmt "$base") | $(fmt "$run") | | not measured on both |" >> "$out/verdicts.md"
    return
  fi
  awk -v l="$id ($factor)" -v n="$n" -v q="$q" -v b="$base" -v r="$run" -v k="$kind" 'BEGIN {
    split(b, x, " "); split(r, y, " "); vb = x[1]; eb = x[2]; vr = y[1]; er = y[2]
    d = vr - vb; e = (k == "own" ? sqrt(eb * eb + er * er) : sqrt(2) * eb)
    v = (e > 0 ? (d * d >= 4 * e * e ? sprintf("**resolved** (%+.1f σ)", d / e) : sprintf("no resolved shift (%+.1f σ)", d / e)) : "no error: the shift alone")
    printf "| %s | %s | %s | %.4g ± %.2g | %.4g ± %.2g | %+.3g ± %.2g | %s |\n", l, n, q, vb, eb, vr, er, d, e, v}' >> "$out/verdicts.md"
}
# a planar flow's bulk g d/dv (cell 3) or its ln deficit below F (cell 5; its error that of ln(g d/dv):
# F's own is common to both sides), as "value se"
bulk_value() {
  bulk_point "$1" "$2" | awk -F'|' -v c="$3" '{split($3, g, / ± /); x = $c; gsub(/ \(.*/, "", x); split(x, a, / ± /)
                                                print a[1], (c == 3 ? g[2] : g[2] / g[1])}'
}
: > "$out/shifts.md"
{
  echo "| run (the one change) | parts | quantity | base | run | shift ± error | verdict |"
  echo "|---|---|---|---|---|---|---|"
} > "$out/verdicts.md"
for id in "${ids[@]}"; do
  base=$(awk -F'\t' -v i="$id" '$1 == i {print $3}' "$here/runs.tsv")
  factor=$(awk -F'\t' -v i="$id" '$1 == i {print $4}' "$here/runs.tsv")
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
  if [[ $flow == planar-* ]]; then
    for c in 3:"the flow's bulk g·d/δv" 5:"its ln deficit below F (fit)"; do
      verdict "$id" "$factor" "$n" "${c#*:}" "$(bulk_value "$out/$left/fit-report.md" "$flow" "${c%%:*}")" \
        "$(bulk_value "$out/$right/fit-report.md" "$flow" "${c%%:*}")" own
    done
  else
    verdict "$id" "$factor" "$n" "the flow's own A" "$(best_A "$out/$left/summary.tsv" "$flow")" "$(best_A "$out/$right/summary.tsv" "$flow")" own
    # (each side's profile as its headline used it): dense_stats' fields 4-5 and 3
    read -r _ _ ml gl el _ < <(dense_stats "$out/$left/profiles/$flow.profile.tsv")
    read -r _ _ mr gr er _ < <(dense_stats "$out/$right/profiles/$flow.profile.tsv")
    verdict "$id" "$factor" "$n" "the flow's g·d/δv at Φs ≥ 0.63" "$gl $el" "$gr $er" own
    verdict "$id" "$factor" "$n" "the flow's densest unflagged Φs" "$ml 0" "$mr 0" own
  fi
  for q in F_zero_phi:"F's fitted zero (20 flows)" A_chute:"A, chutes (20 flows)" A_gravity:"A, gravity flows (20 flows)" \
           F_offset_gravity_vs_chute_window:"gravity − chute offset at Φs 0.57–0.59" pde_rms_all:"PDE RMS, all (20 flows)"; do
    verdict "$id" "$factor" "$n" "${q#*:}" "$(hv "$out/headlines/$left.headline.tsv" "${q%%:*}")" \
      "$(hv "$out/headlines/$right.headline.tsv" "${q%%:*}")" shared
  done
done
echo "cell-study: $out/flow.md, $out/planar.md, $out/shifts.md, $out/verdicts.md" >&2
