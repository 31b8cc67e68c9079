#!/usr/bin/env bash
# The cell study's table (issue 30, section 1): each run of runs.tsv against its base, from their
# committed layer data (data-samples/cell-study/ID/parts, data-samples/long/FLOW/parts).
#   studies/cell/analyse.sh BUILD OUT          (make cell-study: BUILD=build, OUT=results/cell-study)
# (CELL_RUNS, CELL_DATA, CELL_LONG, CELL_PROFILES, CELL_VARIANTS name other runs.tsv, chains, long runs,
# long profiles or variants; its ctest cell-study does)
# Per run: its profile (ngf-average --check-equilibrium --min-strain 25 on the parts so far; a run still
# sampling is marked "interim" with its window), the flow's own numbers, and the 20-flow headline with
# the run's profile in place of its flow's long one (ngf-fit, ngf-compare --headline); then
# ngf-systematics of each run against its base (OUT/shifts.md). The flow's own numbers (OUT/flow.md):
# for a chute the densest unflagged Phi_s, the mean g d/dv of its unflagged layers at Phi_s >= 0.63,
# its best-fit A and PDE RMS (ngf-compare), and its creeping core's layers at Phi_s >= 0.63 that the strain
# rule leaves out (their g d/dv, shown, never fitted); for a planar flow its bulk point as ngf-fit's report lists it
# (I, Phi_s, g d/dv and its deficit below the 20-flow fit's F, the slow planar deficit). OUT/verdicts.md:
# each shift with its statistical error and the spread over the analysis variants
# (studies/systematics/variants.tsv: both sides and the other 19 long flows analysed again, one choice
# changed at a time; ~2 min per run and variant pair here, kept in OUT/variants for the next call).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
# what it reads (the environment may name others, as its test does): the runs, their chains, the long runs
# and their bundled profiles, the analysis variants
runs=${CELL_RUNS:-$here/runs.tsv} cell_runs=${CELL_DATA:-$root/data-samples/cell-study}
long_runs=${CELL_LONG:-$root/data-samples/long} profiles=${CELL_PROFILES:-$root/data-samples/profiles-long}
variants=${CELL_VARIANTS:-$root/studies/systematics/variants.tsv}
build=$(cd "${1:?usage: analyse.sh BUILD OUT}" && pwd) out=${2:?usage: analyse.sh BUILD OUT}
mkdir -p "$out/headlines"
out=$(cd "$out" && pwd)
# the analyses kept from an earlier call (the cuts NAME@N, the variants' sides) hold for the same tools,
# analysis.sh, variants and data only: any other, and they are made again
cache_id=$({ cat "$build"/ngf-average "$build"/ngf-fit "$build"/ngf-compare "$here/analysis.sh" "$variants"
             echo "$cell_runs $long_runs $profiles"; } | cksum)
if [ "$(cat "$out/.cache-id" 2> /dev/null)" != "$cache_id" ]; then
  rm -rf "$out/variants" "$out"/*@* "$out"/headlines/*@*
  echo "$cache_id" > "$out/.cache-id"
fi
# awkt [-v NAME=VALUE ...] PROGRAM FILE...: awk over our tables (table.awk first)
awkt() {
  local vars=()
  while [ "$1" = -v ]; do vars+=(-v "$2"); shift 2; done
  awk "${vars[@]}" -f "$root/lammps-inputs/table.awk" -f <(printf %s "$1") "${@:2}"
}
# shellcheck source=studies/cell/analysis.sh
. "$here/analysis.sh"

# the numbers of one flow, each read in one place (flow.md and planar.md print them, verdicts.md compares
# them):
# dense_stats PROFILE: its window (d/V0), unflagged layers, densest unflagged Phi_s, and the mean g d/dv of
# its unflagged layers at Phi_s >= 0.63 with its error and count (mean "none" when there is none), the
# densest Phi_s's standard error; then the creeping core below the strain rule (the layers flagged for
# their strain alone, in no fit): its layers at Phi_s >= 0.63, their mean g d/dv ("none"), their mean strain
# and the mean's standard error over the layers (statistical only: no variant analyses them)
dense_stats() {
  # (names unlike table.awk's own: it uses k, n, i and x)
  awkt '$col["flags"] == 0 {u++; phi = $col["packing_fraction_smoothed"]; if (phi > m) {m = phi; ms = $col["packing_fraction_smoothed_se"]}
          if (phi >= 0.63) {cnt++; tot += $col["normalized_fluidity"]; tot2 += $col["normalized_fluidity"]^2; one_se = $col["normalized_fluidity_se"]}}
        $col["flags"] == FLAG_STRAIN && $col["packing_fraction_smoothed"] >= 0.63 {cc++; cg += $col["normalized_fluidity"]; cg2 += $col["normalized_fluidity"]^2; cs += $col["strain"]; core_se = $col["normalized_fluidity_se"]}
        END {printf "%.6g %d %.6g ", window_dv0(), u, m
             # (the error of a mean over layers: their scatter; of one layer: its own standard error)
             if (!cnt) printf "none 0 0"; else printf "%.6g %.6g %d", tot / cnt, (cnt > 1 ? sqrt((tot2 - tot * tot / cnt) / (cnt - 1) / cnt) : one_se), cnt
             printf " %.6g %d ", ms, cc
             if (!cc) print "none 0 0"; else printf "%.4g %.3g %.3g\n", cg / cc, cs / cc, (cc > 1 ? sqrt((cg2 - cg * cg / cc) / (cc - 1) / cc) : core_se)}' "$1"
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
  read -r w u m g e c _ cc cg cs ce < <(dense_stats "$p")
  [ -n "$(flow_index "$summary" "$flow")" ] || { echo "analyse.sh: no $flow in $summary" >&2; exit 1; }
  A=$(best_A "$summary" "$flow" | awk '$1 == "none" {print; next} {printf "%.3f ± %.3f", $1, $2}')
  rms=$(awkt -v want="$(flow_index "$summary" "$flow")" '$col["flow"] == want {printf "%.3f", $col["rms_ln_op_pde"]}' "$summary")
  echo "| $name | $state | $(printf '%.3g' "$w") | $u | $(printf '%.4f' "$m") | $([ "$g" = none ] && echo "no layer" || printf '%.3f ± %.3f (%d)' "$g" "$e" "$c") | $A | $rms | $([ "$cg" = none ] && echo "no layer" || printf '%.3f ± %.3f (%d; strain %.3g)' "$cg" "$ce" "$cc" "$cs") |" >> "$out/flow.md"
}

{
  echo "| run | state | window (d/V0) | unflagged layers | densest unflagged Φs | g·d/δv at Φs ≥ 0.63 (layers) | A of the flow | PDE RMS \|ln\| (A = 0.44) | below the strain rule: g·d/δv at Φs ≥ 0.63, mean ± its error over the layers (layers; their mean strain) |"
  echo "|---|---|---|---|---|---|---|---|---|"
} > "$out/flow.md"
{
  echo "| run | state | window (d/V0) | I | Φs | g·d/δv | ln(g·d/δv / F fit) |"
  echo "|---|---|---|---|---|---|---|"
} > "$out/planar.md"
# the long bases the rows name, each once (long/FLOW: the long run, its bundled profile)
while read -r flow; do
  headline "long-$flow" "$profiles/$flow.profile.tsv" "$flow"
  flow_row "long/$flow (base)" "$profiles/$flow.profile.tsv" "$out/long-$flow" done "$flow"
done < <(awk -F'\t' '!/^#/ && $1 != "id" && $3 ~ /^long\// {sub(/^long\//, "", $3); print $3}' "$runs" | sort -u)
ids=()
flow_of() { awk -F'\t' -v i="$1" '$1 == i {print $2}' "$runs"; }
while IFS=$'\t' read -r id flow base factor args; do
  d=$cell_runs/$id
  table=$([[ $flow == planar-* ]] && echo planar.md || echo flow.md)
  [ -e "$d/parts/part-0001.bins.h5" ] || { echo "| $id | not sampled yet | | | | | | | |" >> "$out/$table"; continue; }
  state=$([ -f "$d/.done" ] || grep -q '^CHAIN_DONE' "$d/log.lammps" 2> /dev/null && echo done || echo "interim ($(ls "$d"/parts/part-*.bins.h5 | wc -l) parts)")
  average "$out/$id.profile.tsv" "" "$d"/parts/part-*.bins.h5
  headline "$id" "$out/$id.profile.tsv" "$flow"
  flow_row "$id" "$out/$id.profile.tsv" "$out/$id" "$state" "$flow"
  ids+=("$id")
done < <(awk -F'\t' '!/^#/ && $1 != "id"' "$runs")
# each run against the base it differs from in one factor, over the same window: a run still sampling
# is compared with its base cut to as many parts (the parts of both cover the same stretch of time:
# run.sh scales every step count with sqrt(kappa), so part k of each is the same span in d/V0)
dir_of() { [[ $1 == long/* ]] && echo "$long_runs/${1#long/}" || echo "$cell_runs/$1"; }
nparts() { ls "$1"/parts/part-*.bins.h5 2> /dev/null | wc -l; }
# cut NAME DIR N FLOW: the headline of DIR's first N parts, as NAME@N, and its flow row (a cut made by an
# earlier call is kept; its row is written all the same)
cut() {
  side "" "$1" "$2" "$3" "$4"
  flow_row "$1@$3" "$out/$1@$3.profile.tsv" "$out/$1@$3" "cut to $3 parts" "$4"
}
# verdicts.md, the verdict per quantity: each run's shift from its base over the same parts, with its
# statistical error and the spread the analysis choices give. The flow's own numbers (its best-fit A; its
# unflagged layers at Phi_s >= 0.63; a planar flow's bulk point) come from two independent runs: the
# statistical error of the shift is sqrt(se_run^2 + se_base^2). The 20-flow numbers (F's zero, A per family,
# the offset) differ in one flow of 20: the noise of their shift is at most sqrt(2) se_base (that flow's
# share of se_base is below se_base on either side), the error given. The spread: both sides analysed again
# with each variant of studies/systematics/variants.tsv (one analysis choice changed, the other 19 long flows
# analysed the same way), the RMS of the variants' shifts about the baseline's shift. A shift of 2 total
# errors (sqrt(statistical^2 + spread^2)) or more is resolved.
hv() { awkt -v q="$2" '$col["parameter"] == q {print $col["value"], $col["standard_error"]}' "$1"; }
# a planar flow's bulk g d/dv (cell 3) or its ln deficit below F (cell 5; its error that of ln(g d/dv):
# F's own is common to both sides), as "value se"
bulk_value() {
  bulk_point "$1" "$2" | awk -F'|' -v c="$3" '{split($3, g, / ± /); x = $c; gsub(/ \(.*/, "", x); split(x, a, / ± /)
                                                print a[1], (c == 3 ? g[2] : g[2] / g[1])}'
}
# the quantities of a verdict, "key|label|kind" (kind own: two independent runs; shared: one flow of 20)
chute_quantities=("own_A|the flow's own A|own" "dense_g|the flow's g·d/δv at Φs ≥ 0.63|own" "densest_phi|the flow's densest unflagged Φs|own")
planar_quantities=("bulk_g|the flow's bulk g·d/δv|own" "bulk_deficit|its ln deficit below F (fit)|own")
headline_quantities=("F_zero_phi|F's fitted zero (20 flows)|shared"
                     "F_at_densest_phi|F at the 20 flows' densest Φ (the bound on the zero)|shared"
                     "A_chute|A, chutes (20 flows)|shared"
                     "A_gravity|A, gravity flows (20 flows)|shared"
                     "F_offset_gravity_vs_chute_window|gravity − chute offset at Φs 0.57–0.59|shared"
                     "pde_rms_all|PDE RMS, all (20 flows)|shared")
# numbers TOP NAME FLOW: the quantities of one side (its headline TOP/headlines/NAME.headline.tsv and its
# directory TOP/NAME), a line "key value se" each, "key none" where it has none
numbers() {
  local top=$1 name=$2 flow=$3 v
  if [[ $flow == planar-* ]]; then
    v=$(bulk_value "$top/$name/fit-report.md" "$flow" 3); echo "bulk_g ${v:-none}"
    v=$(bulk_value "$top/$name/fit-report.md" "$flow" 5); echo "bulk_deficit ${v:-none}"
  else
    echo "own_A $(best_A "$top/$name/summary.tsv" "$flow")"
    # (the side's profile as its headline used it): dense_stats' fields 4-5, 3 and 7
    local m g e ms
    read -r _ _ m g e _ ms _ < <(dense_stats "$top/$name/profiles/$flow.profile.tsv")
    echo "dense_g $g $e"
    echo "densest_phi $m $ms"
  fi
  local q
  for q in "${headline_quantities[@]}" "F_zero_beyond_data"; do v=$(hv "$top/headlines/$name.headline.tsv" "${q%%|*}"); echo "${q%%|*} ${v:-none}"; done
}
# core.md, the dense end at equal Phi_s: a chute run's and its base's layers at Phi_s >= 0.625 over the same
# parts, unflagged or flagged for their strain alone (the creeping core, in no fit), in bins of 0.0025 in
# Phi_s: each bin's mean g d/dv with its error (the layers' own standard errors, combined: statistical only,
# and no variant analyses the flagged ones) and its layers (unflagged of all). A mean over layers whose
# shear stress and rate both vanish (the core of a vertical chute, mu -> 0) is a ratio of two small numbers.
# core_rows ID LEFT-PROFILE RIGHT-PROFILE
core_rows() {
  # (names unlike table.awk's own: it uses k, n, i and x)
  awkt -v id="$1" '
    FILENAME != last {side++; last = FILENAME}  # (table.awk passes only data rows)
    (!$col["flags"] || $col["flags"] == FLAG_STRAIN) && $col["packing_fraction_smoothed"] >= 0.625 {
      b = int(($col["packing_fraction_smoothed"] - 0.625) / 0.0025); if (b > bmax) bmax = b
      cnt[side, b]++; un[side, b] += !$col["flags"]; gs[side, b] += $col["normalized_fluidity"]; e2[side, b] += $col["normalized_fluidity_se"]^2}
    function cell(s, b) {return cnt[s, b] ? sprintf("%.3f ± %.3f (%d of %d)", gs[s, b] / cnt[s, b], sqrt(e2[s, b]) / cnt[s, b], un[s, b], cnt[s, b]) : ""}
    END {for (b = 0; b <= bmax; b++) if (cnt[1, b] || cnt[2, b])
           printf "| %s | %.4f–%.4f | %s | %s |\n", id, 0.625 + 0.0025 * b, 0.6275 + 0.0025 * b, cell(1, b), cell(2, b)}' "$2" "$3"
}
# verdict_rows ID FACTOR N FLOW NUMBERS-DIR: the rows of one run, from NUMBERS-DIR/{baseline,VARIANT}.{base,run}
verdict_rows() {
  local id=$1 factor=$2 n=$3 flow=$4 nd=$5 qs q
  if [[ $flow == planar-* ]]; then qs=("${planar_quantities[@]}" "${headline_quantities[@]}"); else qs=("${chute_quantities[@]}" "${headline_quantities[@]}"); fi
  for q in "${qs[@]}"; do
    IFS='|' read -r key label kind <<<"$q"
    # F's zero beyond the densest data on both sides: the fit's extrapolation, the bound is the next row
    if [ "$key" = F_zero_phi ] && [ "$(awk '$1 == "F_zero_beyond_data" {n += ($2 == 1)} END {print n + 0}' "$nd/baseline.base" "$nd/baseline.run")" = 2 ]; then
      label="$label, beyond the data on both sides (an extrapolation; the bound: the next row)"
    fi
    local files=("$nd/baseline.base" "$nd/baseline.run") v
    for v in "${variant_names[@]}"; do files+=("$nd/$v.base" "$nd/$v.run"); done
    awk -v key="$key" -v l="$id ($factor)" -v n="$n" -v q="$label" -v k="$kind" -v cells="$out/summary.cells" -v id="$id" '
      $1 == key {val[FILENAME] = $2; se[FILENAME] = $3}
      function pmf(e) {return e > 0 ? sprintf(" ± %.2g", e) : " (no statistical error)"}
      function fmt(x, e) {return (x == "" || x == "none") ? "no layer" : sprintf("%.4g%s", x, pmf(e))}
      END {
        b = ARGV[1]; r = ARGV[2]
        if (val[b] == "" || val[b] == "none" || val[r] == "" || val[r] == "none") {
          printf "| %s | %s | %s | %s | %s | | | | not measured on both |\n", l, n, q, fmt(val[b], se[b]), fmt(val[r], se[r])
          print id "\t" key "\t–" >> cells; exit}
        d = val[r] - val[b]; e = (k == "own" ? sqrt(se[b]^2 + se[r]^2) : sqrt(2) * se[b])
        # the variants: each one measured on both sides
        for (i = 3; i < ARGC; i += 2) {
          vb = ARGV[i]; vr = ARGV[i + 1]
          if (val[vb] == "" || val[vb] == "none" || val[vr] == "" || val[vr] == "none") continue
          dv = val[vr] - val[vb]; c++; s2 += (dv - d)^2
          sb2 += (val[vb] - val[b])^2; sr2 += (val[vr] - val[r])^2  # (the values of both sides spread too)
          if (c == 1 || dv < lo) lo = dv; if (c == 1 || dv > hi) hi = dv
        }
        if (!c) {sp = "no variant measures it"; range = ""; t = e}
        else {spread = sqrt(s2 / c); sp = sprintf("%.2g (%d)", spread, c); range = sprintf("%+.3g … %+.3g", lo, hi); t = sqrt(e^2 + spread^2)}
        # (a number with no statistical error, the PDE RMS, is never resolved: its noise is not known, and
        # the spread alone does not bound it)
        v = (e > 0 ? (d * d >= 4 * t * t ? sprintf("**resolved** (%+.1f total errors)", d / t) : sprintf("no resolved shift (%+.1f total errors)", d / t)) \
                   : (t > 0 ? sprintf("not judged: no statistical error (%+.1f spreads)", d / t) : "not judged: no error"))
        vs = (c ? sprintf(" (%.2g)", sqrt(sb2 / c)) : ""); vr_s = (c ? sprintf(" (%.2g)", sqrt(sr2 / c)) : "")
        printf "| %s | %s | %s | %.4g%s%s | %.4g%s%s | %+.3g%s | %s | %s | %s |\n", l, n, q, val[b], pmf(se[b]), vs, val[r], pmf(se[r]), vr_s, d, pmf(e), sp, range, v
        # summary.md: the shift ± its statistical error (the spread), in bold where resolved
        # (a number with no statistical error, the PDE RMS: its shift and the spread alone)
        cell = sprintf("%+.2g%s (%s)", d, e > 0 ? sprintf(" ± %.2g", e) : "", c ? sprintf("%.2g", spread) : "–")
        print id "\t" key "\t" (e > 0 && d * d >= 4 * t * t ? "**" cell "**" : cell) >> cells}' \
      "${files[@]}"
  done
}
: > "$out/shifts.md"
{
  echo "| run (against its base, over the same parts) | Φs | base: g·d/δv ± its error (unflagged of all layers) | run: g·d/δv ± its error (unflagged of all layers) |"
  echo "|---|---|---|---|"
} > "$out/core.md"
: > "$out/summary.cells"
{
  echo "| run (the one change) | parts | quantity | base ± statistical error (spread over the variants) | run ± statistical error (spread) | shift ± statistical error | spread over the analysis variants (RMS; variants measuring it) | the variants' shifts (lowest … highest) | verdict |"
  echo "|---|---|---|---|---|---|---|---|---|"
} > "$out/verdicts.md"
for id in "${ids[@]}"; do
  base=$(awk -F'\t' -v i="$id" '$1 == i {print $3}' "$runs")
  factor=$(awk -F'\t' -v i="$id" '$1 == i {print $4}' "$runs")
  flow=$(flow_of "$id")
  b=$([[ $base == long/* ]] && echo "long-${base#long/}" || echo "$base")
  [ -f "$out/headlines/$b.headline.tsv" ] || { echo "## $id: its base $b has no data yet" >> "$out/shifts.md"; continue; }
  nr=$(nparts "$(dir_of "$id")") nb=$(nparts "$(dir_of "$base")")
  n=$((nr < nb ? nr : nb))
  left=$b right=$id
  if [ "$nb" -gt "$n" ]; then left=$b@$n; cut "$b" "$(dir_of "$base")" "$n" "$flow"; fi
  if [ "$nr" -gt "$n" ]; then right=$id@$n; cut "$id" "$(dir_of "$id")" "$n" "$flow"; fi
  { echo "## $id against $b, both over their first $n parts"; echo
    "$build/ngf-systematics" -q "$out/headlines/$left.headline.tsv" "$out/headlines/$right.headline.tsv" -o "$out/$id.shifts.tsv" --report -
    echo; } >> "$out/shifts.md"
  if [[ $flow != planar-* ]]; then core_rows "$id ($n parts)" "$out/$left/profiles/$flow.profile.tsv" "$out/$right/profiles/$flow.profile.tsv" >> "$out/core.md"; fi
  nd=$out/numbers/$id
  mkdir -p "$nd"
  numbers "$out" "$left" "$flow" > "$nd/baseline.base"
  numbers "$out" "$right" "$flow" > "$nd/baseline.run"
  for k in "${!variant_names[@]}"; do
    v=${variant_names[$k]}
    side "$k" "$b" "$(dir_of "$base")" "$n" "$flow"
    side "$k" "$id" "$(dir_of "$id")" "$n" "$flow"
    numbers "$out/variants/$v" "$b@$n" "$flow" > "$nd/$v.base"
    numbers "$out/variants/$v" "$id@$n" "$flow" > "$nd/$v.run"
    if [ -t 2 ]; then printf '\rcell-study: %s, analysis variant %d of %d ' "$id" $((k + 1)) "${#variant_names[@]}" >&2; fi
  done
  if [ -t 2 ]; then printf '\n' >&2; fi
  verdict_rows "$id" "$factor" "$n" "$flow" "$nd" >> "$out/verdicts.md"
done
# summary.md: a run per row, a quantity per column (the chutes' and the planar flows' quantities apart)
summary_table() {  # TITLE QUANTITY...
  local title=$1 q k
  shift
  local keys=() heads=()
  for q in "$@"; do IFS='|' read -r k label _ <<<"$q"; keys+=("$k"); heads+=("$label"); done
  local rows
  rows=$(awk -F'\t' -v keys="${keys[*]}" 'BEGIN {nk = split(keys, K, " ")} {c[$1, $2] = $3; if (!($1 in seen)) {seen[$1] = 1; o[++n] = $1}}
           END {for (i = 1; i <= n; i++) if ((o[i], K[1]) in c) {line = "| " o[i]; for (j = 1; j <= nk; j++) line = line " | " c[o[i], K[j]]; print line " |"}}' \
           "$out/summary.cells")
  [ -n "$rows" ] || return 0
  echo "$title"; echo
  printf '| run |'; printf ' %s |' "${heads[@]}"; echo
  printf '|---|'; printf -- '---|%.0s' "${heads[@]}"; echo
  echo "$rows"; echo
}
{
  echo "Each run's shift from its base over the same parts: the shift ± its statistical error (the spread over"
  echo "the analysis variants); in bold where it is 2 total errors or more (verdicts.md has each side, the"
  echo "variants' range and the parts compared)."
  echo
  summary_table "Chutes:" "${chute_quantities[@]}" "${headline_quantities[@]}"
  summary_table "Planar flows:" "${planar_quantities[@]}" "${headline_quantities[@]}"
} > "$out/summary.md"
rm -f "$out/summary.cells"
echo "cell-study: $out/flow.md, $out/planar.md, $out/core.md, $out/shifts.md, $out/verdicts.md, $out/summary.md" >&2
