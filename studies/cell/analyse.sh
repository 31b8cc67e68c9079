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
# changed at a time; ~2 min per run and variant pair here, kept in OUT/variants for the next call). The
# errors of a mean over layers and of a 20-flow number's shift come from a delete-one-part jackknife of the
# flow's parts (OUT/NAME@N.jk: N profiles, N headlines; ~8 s a headline, kept too). OUT/core.md: a chute
# run's and its base's layers at Phi_s >= 0.625, unflagged and in the creeping core, at equal Phi_s.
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
# the analyses kept from an earlier call (each run's first N parts as NAME@N and their jackknives, the
# variants' sides, the long bases' headlines) hold for the same tools, analysis.sh, variants, long profiles
# and data only: any other, and they are made again (a chain's committed parts do not change)
cache_id=$({ cat "$build"/ngf-average "$build"/ngf-fit "$build"/ngf-compare "$here/analysis.sh" "$variants" "$profiles"/*.profile.tsv
             echo "$cell_runs $long_runs $profiles"; } | cksum)
if [ "$(cat "$out/.cache-id" 2> /dev/null)" != "$cache_id" ]; then
  rm -rf "$out/variants" "$out"/*@* "$out"/headlines/*@* "$out"/long-* "$out"/headlines/long-*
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

# jk_means MODE PROFILE JK-DIR: the mean g d/dv over groups of PROFILE's layers, each with its delete-one-part
# jackknife error (JK-DIR/k.profile.tsv: the same parts with part k left out; the same layers, whatever their
# flags there), a line "GROUP MEAN SE LAYERS UNFLAGGED" each (SE 0: JK-DIR has fewer than 2 profiles).
# MODE dense: "dense", the unflagged layers at Phi_s >= 0.63, and "core", the layers there flagged for their
# strain alone (the creeping core, in no fit); MODE bins: the layers at Phi_s >= 0.625, unflagged or flagged
# for their strain alone, in bins of 0.0025 in Phi_s (GROUP: the bin's index from 0.625); MODE pooled: those
# layers at Phi_s 0.635-0.645 in one group, "pooled" (where the gap's creeping core and its base's meet).
jk_means() {
  local jk=()
  if [ -n "$3" ]; then jk=("$3"/*.profile.tsv); fi
  # (names unlike table.awk's own: it uses k, n, i and x)
  awkt -v mode="$1" '
    FILENAME != last {f++; last = FILENAME}  # (table.awk passes only data rows; file 1 is the profile)
    f == 1 {fl = $col["flags"]; phi = $col["packing_fraction_smoothed"]; grp = ""
            if (mode == "dense" && phi >= 0.63) grp = (fl == 0 ? "dense" : (fl == FLAG_STRAIN ? "core" : ""))
            if (mode == "bins" && phi >= 0.625 && (!fl || fl == FLAG_STRAIN)) grp = int((phi - 0.625) / 0.0025)
            if (mode == "pooled" && phi >= 0.635 && phi < 0.645 && (!fl || fl == FLAG_STRAIN)) grp = "pooled"
            if (grp == "") next
            if (!(grp in cnt)) gl[++ng] = grp
            of[$col["layer"]] = grp; cnt[grp]++; un[grp] += !fl; tot[grp] += $col["normalized_fluidity"]; next}
    ($col["layer"] in of) {g = of[$col["layer"]]; jt[f, g] += $col["normalized_fluidity"]; jc[f, g]++}
    END {nj = f - 1
         for (a = 1; a <= ng; a++) {g = gl[a]
           for (j = 2; j <= f; j++) {
             if (jc[j, g] != cnt[g]) {print "analyse.sh: the jackknife profile " j - 1 " lacks layers of group " g > "/dev/stderr"; exit 1}
             th[j - 1] = jt[j, g] / cnt[g]}
           printf "%s %.6g %.6g %d %d\n", g, tot[g] / cnt[g], jackknife_se(th, nj), cnt[g], un[g]}}' "$2" "${jk[@]}"
}
# the numbers of one flow, each read in one place (flow.md and planar.md print them, verdicts.md compares
# them):
# dense_stats PROFILE JK-DIR: its window (d/V0), unflagged layers, densest unflagged Phi_s, and the mean g d/dv
# of its unflagged layers at Phi_s >= 0.63 with its error (jk_means) and count (mean "none" when there is
# none), the densest Phi_s's standard error; then the creeping core below the strain rule (the layers
# flagged for their strain alone, in no fit): its layers at Phi_s >= 0.63, their mean g d/dv ("none"), their
# mean strain and the mean's error (jk_means: statistical only, no variant analyses them). JK-DIR empty
# (a variant's side, whose value alone the verdicts use): the errors are 0.
dense_stats() {
  local w u m ms cs g=none e=0 c=0 cg=none ce=0 cc=0 grp mean se cnt groups
  read -r w u m ms cs < <(awkt '$col["flags"] == 0 {u++; phi = $col["packing_fraction_smoothed"]; if (phi > m) {m = phi; ms = $col["packing_fraction_smoothed_se"]}}
        $col["flags"] == FLAG_STRAIN && $col["packing_fraction_smoothed"] >= 0.63 {cc++; cs += $col["strain"]}
        END {printf "%.6g %d %.6g %.6g %.3g\n", window_dv0(), u, m, ms, (cc ? cs / cc : 0)}' "$1")
  groups=$(jk_means dense "$1" "$2")
  while read -r grp mean se cnt _; do
    if [ "$grp" = dense ]; then g=$mean e=$se c=$cnt; else cg=$(printf '%.4g' "$mean") ce=$(printf '%.3g' "$se") cc=$cnt; fi
  done <<<"$groups"
  echo "$w $u $m $g $e $c $ms $cc $cg $cs $ce"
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

# flow_row NAME PROFILE DIR STATE FLOW [JK-DIR]: the flow's own numbers, a Markdown row of flow.md (chutes,
# gravity flows; JK-DIR: PROFILE's jackknife) or planar.md (planar flows)
flow_row() {
  local name=$1 p=$2 dir=$3 state=$4 flow=$5 jk=${6:-}
  if [[ $flow == planar-* ]]; then
    local point
    point=$(bulk_point "$dir/fit-report.md" "$flow" | awk -F'|' '{print $1 " | " $2 " | " $3 " | " $5}')
    # none: no layer has the strain (>= 25) yet, so the fit left the flow out
    [ -n "$point" ] || point="no layer reaches the strain 25 yet | | | "
    echo "| $name | $state | $(awkt 'END {printf "%.3g", window_dv0()}' "$p") | $point |" >> "$out/planar.md"
    return
  fi
  local w u m g e c A rms summary=$dir/summary.tsv
  read -r w u m g e c _ cc cg cs ce <<<"$(dense_stats "$p" "$jk")"
  [ -n "$(flow_index "$summary" "$flow")" ] || { echo "analyse.sh: no $flow in $summary" >&2; exit 1; }
  A=$(best_A "$summary" "$flow" | awk '$1 == "none" {print; next} {printf "%.3f ± %.3f", $1, $2}')
  rms=$(awkt -v want="$(flow_index "$summary" "$flow")" '$col["flow"] == want {printf "%.3f", $col["rms_ln_op_pde"]}' "$summary")
  echo "| $name | $state | $(printf '%.3g' "$w") | $u | $(printf '%.4f' "$m") | $([ "$g" = none ] && echo "no layer" || printf '%.3f ± %.3f (%d)' "$g" "$e" "$c") | $A | $rms | $([ "$cg" = none ] && echo "no layer" || printf '%.3f ± %.3f (%d; strain %.3g)' "$cg" "$ce" "$cc" "$cs") |" >> "$out/flow.md"
}

{
  echo "| run | state | window (d/V0) | unflagged layers | densest unflagged Φs | g·d/δv at Φs ≥ 0.63 (layers) | A of the flow | PDE RMS \|ln\| (A = 0.44) | below the strain rule: g·d/δv at Φs ≥ 0.63, mean ± its error (layers; their mean strain) |"
  echo "|---|---|---|---|---|---|---|---|---|"
} > "$out/flow.md"
{
  echo "| run | state | window (d/V0) | I | Φs | g·d/δv | ln(g·d/δv / F fit) |"
  echo "|---|---|---|---|---|---|---|"
} > "$out/planar.md"
dir_of() { [[ $1 == long/* ]] && echo "$long_runs/${1#long/}" || echo "$cell_runs/$1"; }
# nparts DIR: its parts, counted once per call (a chain still sampling adds parts while this runs: every
# table is made of the parts counted first)
declare -A parts_counted=()
nparts() { echo "${parts_counted[$1]:-$(ls "$1"/parts/part-*.bins.h5 2> /dev/null | wc -l)}"; }
# the long bases the rows name, each once (long/FLOW: the long run, its bundled profile, made from all its
# parts with the baseline's options)
while read -r flow; do
  n=$(nparts "$long_runs/$flow")
  [ -f "$out/headlines/long-$flow.headline.tsv" ] || headline "long-$flow" "$profiles/$flow.profile.tsv" "$flow"
  jackknife "long-$flow" "$long_runs/$flow" "$n"
  flow_row "long/$flow (base)" "$profiles/$flow.profile.tsv" "$out/long-$flow" done "$flow" "$out/long-$flow@$n.jk"
done < <(awk -F'\t' '!/^#/ && $1 != "id" && $3 ~ /^long\// {sub(/^long\//, "", $3); print $3}' "$runs" | sort -u)
ids=()
flow_of() { awk -F'\t' -v i="$1" '$1 == i {print $2}' "$runs"; }
while IFS=$'\t' read -r id flow base factor args; do
  d=$cell_runs/$id
  parts_counted[$d]=$(nparts "$d") n=${parts_counted[$d]}
  table=$([[ $flow == planar-* ]] && echo planar.md || echo flow.md)
  # (a mean's error needs the parts' jackknife, so 2 parts at least)
  [ "$n" -ge 2 ] || { echo "| $id | $([ "$n" = 0 ] && echo "not sampled yet" || echo "1 part, fewer than 2 yet") | | | | | | | |" >> "$out/$table"; continue; }
  state=$([ -f "$d/.done" ] || grep -q '^CHAIN_DONE' "$d/log.lammps" 2> /dev/null && echo done || echo "interim ($n parts)")
  # its parts so far, NAME@N (kept from an earlier call), under its own name too: the tables' and the bundle's
  side "" "$id" "$d" "$n" "$flow"
  rm -rf "${out:?}/$id" && ln -s "$id@$n" "$out/$id"
  cp "$out/$id@$n.profile.tsv" "$out/$id.profile.tsv"
  cp "$out/headlines/$id@$n.headline.tsv" "$out/headlines/$id.headline.tsv"
  jackknife "$id" "$d" "$n"
  flow_row "$id" "$out/$id.profile.tsv" "$out/$id" "$state" "$flow" "$out/$id@$n.jk"
  ids+=("$id")
done < <(awk -F'\t' '!/^#/ && $1 != "id"' "$runs")
# each run against the base it differs from in one factor, over the same window: a run still sampling
# is compared with its base cut to as many parts (the parts of both cover the same stretch of time:
# run.sh scales every step count with sqrt(kappa), so part k of each is the same span in d/V0)
# cut NAME DIR N FLOW: the headline of DIR's first N parts, as NAME@N, and its flow row (a cut made by an
# earlier call is kept; its row is written all the same)
cut() {
  side "" "$1" "$2" "$3" "$4"
  jackknife "$1" "$2" "$3"
  flow_row "$1@$3" "$out/$1@$3.profile.tsv" "$out/$1@$3" "cut to $3 parts" "$4" "$out/$1@$3.jk"
}
# verdicts.md, the verdict per quantity: each run's shift from its base over the same parts, with its
# statistical error and the spread the analysis choices give. The flow's own numbers (its best-fit A; its
# unflagged layers at Phi_s >= 0.63; a planar flow's bulk point) come from two independent runs: the
# statistical error of the shift is sqrt(se_run^2 + se_base^2). The 20-flow numbers (F's zero, A per family,
# the offset, the PDE RMS) differ in that one flow of 20: the noise of their shift is that flow's, each side's
# delete-one-part jackknife (jk_headlines: the headline again with one of the flow's parts left out each time),
# combined as sqrt(jk_run^2 + jk_base^2); the sides show the 20-flow number's own error. The spread: both sides analysed again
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
# numbers TOP NAME FLOW [JK-DIR]: the quantities of one side (its headline TOP/headlines/NAME.headline.tsv
# and its directory TOP/NAME; JK-DIR: its profile's jackknife, for the baseline's errors), a line
# "key value se" each, "key none" where it has none
numbers() {
  local top=$1 name=$2 flow=$3 jk=${4:-} v
  if [[ $flow == planar-* ]]; then
    v=$(bulk_value "$top/$name/fit-report.md" "$flow" 3); echo "bulk_g ${v:-none}"
    v=$(bulk_value "$top/$name/fit-report.md" "$flow" 5); echo "bulk_deficit ${v:-none}"
  else
    echo "own_A $(best_A "$top/$name/summary.tsv" "$flow")"
    # (the side's profile as its headline used it): dense_stats' fields 4-5, 3 and 7
    local m g e ms
    read -r _ _ m g e _ ms _ <<<"$(dense_stats "$top/$name/profiles/$flow.profile.tsv" "$jk")"
    echo "dense_g $g $e"
    echo "densest_phi $m $ms"
  fi
  # (a 20-flow number: its value and error, and where the side has its jackknife's headlines, the
  # jackknife's error over this flow's parts)
  local q jh=()
  if [ -n "$jk" ] && [ -f "$jk/.headlines" ]; then jh=("$jk"/headlines/*.headline.tsv); fi
  for q in "${headline_quantities[@]}"; do
    v=$(hv "$top/headlines/$name.headline.tsv" "${q%%|*}")
    if [ -n "$v" ] && [ "${#jh[@]}" -gt 0 ]; then v="$v $(jk_se "${q%%|*}" "${jh[@]}")"; fi
    echo "${q%%|*} ${v:-none}"
  done
  v=$(hv "$top/headlines/$name.headline.tsv" F_zero_beyond_data); echo "F_zero_beyond_data ${v:-none}"
}
# jk_se KEY HEADLINE...: the delete-one-part jackknife error of a headline number over the headlines of a
# side's jackknife ("none" where one of them lacks it or there are fewer than 2; 0 where all agree to
# rounding: a number that does not depend on this flow, the gravity flows' A of a chute run)
jk_se() {
  awkt -v q="$1" '$col["parameter"] == q && $col["value"] ~ /^[-+]?[0-9.]/ {v[++m] = $col["value"]}
    END {if (m < 2 || m != ARGC - 1) {print "none"; exit}
         e = jackknife_se(v, m); t = v[1] < 0 ? -v[1] : v[1]
         printf "%.6g\n", (e <= 1e-9 * t ? 0 : e)}' "${@:2}"
}
# core.md, the dense end at equal Phi_s: a chute run's and its base's layers at Phi_s >= 0.625 over the same
# parts, unflagged or flagged for their strain alone (the creeping core, in no fit), in bins of 0.0025 in
# Phi_s: each bin's mean g d/dv with its error (jk_means: the delete-one-part jackknife; statistical only,
# and no variant analyses the flagged layers) and its layers (unflagged of all). A mean over layers whose
# shear stress and rate both vanish (the core of a vertical chute, mu -> 0) is a ratio of two small numbers.
# core_rows ID LEFT-PROFILE LEFT-JK-DIR RIGHT-PROFILE RIGHT-JK-DIR
core_rows() {
  local left right
  left=$(jk_means bins "$2" "$3"; jk_means pooled "$2" "$3") right=$(jk_means bins "$4" "$5"; jk_means pooled "$4" "$5")
  awk -v id="$1" '
    {side = (FILENAME == "-" ? 1 : 2); cell[side, $1] = sprintf("%.3f ± %.3f (%d of %d)", $2, $3, $5, $4); m[side, $1] = $2; e[side, $1] = $3
     if ($1 != "pooled" && $1 > bmax) bmax = $1}
    END {for (b = 0; b <= bmax; b++) if ((1, b) in cell || (2, b) in cell)
           printf "| %s | %.4f–%.4f | %s | %s |\n", id, 0.625 + 0.0025 * b, 0.6275 + 0.0025 * b, cell[1, b], cell[2, b]
         # the layers at Phi_s 0.635-0.645 pooled, and run - base with its error (two independent runs)
         if ((1, "pooled") in cell && (2, "pooled") in cell)
           printf "| %s | 0.635–0.645, pooled | %s | %s; run − base %+.3f ± %.3f |\n", id, cell[1, "pooled"], cell[2, "pooled"],
                  m[2, "pooled"] - m[1, "pooled"], sqrt(e[1, "pooled"]^2 + e[2, "pooled"]^2)}' - <(printf '%s\n' "$right") <<<"$left"
}
# verdict_rows ID FACTOR N FLOW NUMBERS-DIR: the rows of one run, from NUMBERS-DIR/{baseline,VARIANT}.{base,run}
verdict_rows() {
  local id=$1 factor=$2 n=$3 flow=$4 nd=$5 qs q extrap
  if [[ $flow == planar-* ]]; then qs=("${planar_quantities[@]}" "${headline_quantities[@]}"); else qs=("${chute_quantities[@]}" "${headline_quantities[@]}"); fi
  for q in "${qs[@]}"; do
    IFS='|' read -r key label kind <<<"$q"
    # F's zero beyond the densest data on both sides: the fit's extrapolation, the bound is the next row
    if [ "$key" = F_zero_phi ] && [ "$(awk '$1 == "F_zero_beyond_data" {n += ($2 == 1)} END {print n + 0}' "$nd/baseline.base" "$nd/baseline.run")" = 2 ]; then
      label="$label, beyond the data on both sides (an extrapolation; the bound: the next row)" extrap=1
    else extrap=0
    fi
    local files=("$nd/baseline.base" "$nd/baseline.run") v
    for v in "${variant_names[@]}"; do files+=("$nd/$v.base" "$nd/$v.run"); done
    awk -v key="$key" -v l="$id ($factor)" -v n="$n" -v q="$label" -v k="$kind" -v cells="$out/summary.cells" -v id="$id" -v extrap="$extrap" '
      $1 == key {val[FILENAME] = $2; se[FILENAME] = $3; jse[FILENAME] = $4}
      function pmf(e) {return e > 0 ? sprintf(" ± %.2g", e) : " (no statistical error)"}
      function fmt(x, e) {return (x == "" || x == "none") ? "no layer" : sprintf("%.4g%s", x, pmf(e))}
      END {
        b = ARGV[1]; r = ARGV[2]
        if (val[b] == "" || val[b] == "none" || val[r] == "" || val[r] == "none") {
          printf "| %s | %s | %s | %s | %s | | | | not measured on both |\n", l, n, q, fmt(val[b], se[b]), fmt(val[r], se[r])
          print id "\t" key "\t–" >> cells; exit}
        d = val[r] - val[b]
        # (a 20-flow number: the noise of the one flow in which the sides differ, the jackknife of each side
        # over its parts; none where a side has none)
        e = (k == "own" ? sqrt(se[b]^2 + se[r]^2) : (jse[b] ~ /^[0-9]/ && jse[r] ~ /^[0-9]/ ? sqrt(jse[b]^2 + jse[r]^2) : 0))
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
        # (a shift with no statistical error, a side without its jackknife, is never resolved: its noise is not
        # known, and the spread alone does not bound it)
        # (a 20-flow number whose jackknife does not move on either side does not depend on this flow)
        free = (k == "shared" && jse[b] == "0" && jse[r] == "0" && d == 0)
        v = free ? "unaffected: the number does not depend on this flow" : (e > 0 ? (d * d >= 4 * t * t ? sprintf("**resolved** (%+.1f total errors)", d / t) : sprintf("no resolved shift (%+.1f total errors)", d / t)) \
                   : (t > 0 ? sprintf("not judged: no statistical error (%+.1f spreads)", d / t) : "not judged: no error"))
        # (a zero beyond the data on both sides: the fit moves its extrapolation, which measures no zero)
        res = (e > 0 && d * d >= 4 * t * t)
        if (extrap && res) {v = sprintf("the extrapolation moves (%+.1f total errors): no measured shift of the zero", d / t); res = 0}
        vs = (c ? sprintf(" (%.2g)", sqrt(sb2 / c)) : ""); vr_s = (c ? sprintf(" (%.2g)", sqrt(sr2 / c)) : "")
        printf "| %s | %s | %s | %.4g%s%s | %.4g%s%s | %+.3g%s | %s | %s | %s |\n", l, n, q, val[b], pmf(se[b]), vs, val[r], pmf(se[r]), vr_s, d, (free ? "" : pmf(e)), sp, range, v
        # summary.md: the shift ± its statistical error (the spread), in bold where resolved
        # (a shift with no statistical error: its value and the spread alone)
        cell = free ? "unaffected" : sprintf("%+.2g%s (%s)%s", d, e > 0 ? sprintf(" ± %.2g", e) : "", c ? sprintf("%.2g", spread) : "–", extrap ? ", extrapolated" : "")
        print id "\t" key "\t" (res ? "**" cell "**" : cell) >> cells}' \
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
  if [[ $flow != planar-* ]]; then
    core_rows "$id ($n parts)" "$out/$left/profiles/$flow.profile.tsv" "$out/$b@$n.jk" "$out/$right/profiles/$flow.profile.tsv" "$out/$id@$n.jk" >> "$out/core.md"
  fi
  nd=$out/numbers/$id
  mkdir -p "$nd"
  jk_headlines "$b" "$n" "$flow"
  jk_headlines "$id" "$n" "$flow"
  numbers "$out" "$left" "$flow" "$out/$b@$n.jk" > "$nd/baseline.base"
  numbers "$out" "$right" "$flow" "$out/$id@$n.jk" > "$nd/baseline.run"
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
