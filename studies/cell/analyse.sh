#!/usr/bin/env bash
# The cell study's table (issue 30, section 1): each run of runs.tsv against its base, from their
# committed layer data (data-samples/cell-study/ID/parts, data-samples/long/FLOW/parts).
#   studies/cell/analyse.sh BUILD OUT          (make cell-study: BUILD=build, OUT=results/cell-study)
# (CELL_RUNS, CELL_DATA, CELL_LONG, CELL_PROFILES, CELL_VARIANTS name other runs.tsv, chains, long runs,
# long profiles or variants; its ctest cell-study does)
# This script runs the tools and names files; it computes nothing. Per run: its profile (ngf-average
# --check-equilibrium --min-strain 25 on the parts so far; a run still sampling is marked "interim"), and
# the 20-flow headline with the run's profile in place of its flow's long one (ngf-fit, ngf-compare
# --headline); ngf-systematics of each run against its base (OUT/shifts.md); both sides again under each
# analysis variant (studies/systematics/variants.tsv, the other 19 long flows with them; ~2 min per run and
# variant pair here, kept in OUT/variants for the next call); the delete-one-part jackknife of each flow's
# parts (OUT/NAME@N.jk: N profiles, N headlines; ~8 s a headline, kept too). What it made is listed in
# OUT/plan.tsv, from which ngf-study cell computes the tables (src/study/cell_study.hpp: every mean, error,
# shift and verdict): OUT/flow.md and planar.md (each flow's own numbers), core.md (the dense end at equal
# Phi_s), verdicts.md (each quantity's shift, its statistical error, the variants' spread, the verdict) and
# summary.md.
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
# shellcheck source=studies/cell/analysis.sh
. "$here/analysis.sh"
# the plan: what was made and where (io/study_plan.hpp); ngf-study reads it and computes every number
plan=$out/plan.tsv
echo "# study_plan = ngf-study-plan 1" > "$plan.tmp"
row() { local IFS=$'\t'; echo "$*" >> "$plan.tmp"; }
table_of() { [[ $1 == planar-* ]] && echo planar || echo flow; }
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
  row flow "$(table_of "$flow")" "long/$flow (base)" done "$flow" "$profiles/$flow.profile.tsv" "$out/long-$flow" "$out/long-$flow@$n.jk"
done < <(awk -F'\t' '!/^#/ && $1 != "id" && $3 ~ /^long\// {sub(/^long\//, "", $3); print $3}' "$runs" | sort -u)
ids=()
flow_of() { awk -F'\t' -v i="$1" '$1 == i {print $2}' "$runs"; }
while IFS=$'\t' read -r id flow base factor args; do
  d=$cell_runs/$id
  parts_counted[$d]=$(nparts "$d") n=${parts_counted[$d]}
  # (a mean's error needs the parts' jackknife, so 2 parts at least)
  [ "$n" -ge 2 ] || { row note "$(table_of "$flow")" "$id" "$([ "$n" = 0 ] && echo "not sampled yet" || echo "1 part, fewer than 2 yet")"; continue; }
  state=$([ -f "$d/.done" ] || grep -q '^CHAIN_DONE' "$d/log.lammps" 2> /dev/null && echo done || echo "interim ($n parts)")
  # its parts so far, NAME@N (kept from an earlier call), under its own name too: the tables' and the bundle's
  side "" "$id" "$d" "$n" "$flow"
  rm -rf "${out:?}/$id" && ln -s "$id@$n" "$out/$id"
  cp "$out/$id@$n.profile.tsv" "$out/$id.profile.tsv"
  cp "$out/headlines/$id@$n.headline.tsv" "$out/headlines/$id.headline.tsv"
  jackknife "$id" "$d" "$n"
  row flow "$(table_of "$flow")" "$id" "$state" "$flow" "$out/$id.profile.tsv" "$out/$id" "$out/$id@$n.jk"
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
  row flow "$(table_of "$4")" "$1@$3" "cut to $3 parts" "$4" "$out/$1@$3.profile.tsv" "$out/$1@$3" "$out/$1@$3.jk"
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
: > "$out/shifts.md"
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
    row core "$id ($n parts)" "$out/$left/profiles/$flow.profile.tsv" "$out/$b@$n.jk" "$out/$right/profiles/$flow.profile.tsv" "$out/$id@$n.jk"
  fi
  jk_headlines "$b" "$n" "$flow"
  jk_headlines "$id" "$n" "$flow"
  row compare "$id" "$factor" "$n" "$flow"
  row side "$id" baseline base "$out/$left" "$out/headlines/$left.headline.tsv" "$out/$b@$n.jk"
  row side "$id" baseline run "$out/$right" "$out/headlines/$right.headline.tsv" "$out/$id@$n.jk"
  for k in "${!variant_names[@]}"; do
    v=${variant_names[$k]}
    side "$k" "$b" "$(dir_of "$base")" "$n" "$flow"
    side "$k" "$id" "$(dir_of "$id")" "$n" "$flow"
    row side "$id" "$v" base "$out/variants/$v/$b@$n" "$out/variants/$v/headlines/$b@$n.headline.tsv" -
    row side "$id" "$v" run "$out/variants/$v/$id@$n" "$out/variants/$v/headlines/$id@$n.headline.tsv" -
    if [ -t 2 ]; then printf '\rcell-study: %s, analysis variant %d of %d ' "$id" $((k + 1)) "${#variant_names[@]}" >&2; fi
  done
  if [ -t 2 ]; then printf '\n' >&2; fi
done
mv "$plan.tmp" "$plan"
# the tables: flow.md, planar.md, core.md, verdicts.md, summary.md
"$build/ngf-study" cell "$plan" --out-dir "$out"
echo "cell-study: $out/flow.md, $out/planar.md, $out/core.md, $out/shifts.md, $out/verdicts.md, $out/summary.md" >&2
