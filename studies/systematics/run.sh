#!/usr/bin/env bash
# Every headline number with its systematic error and its cost (issue 30, sections 0 and 2), from the
# committed layer data of the 20 long chains (data-samples/long/FLOW/parts): no LAMMPS.
#   studies/systematics/run.sh BUILD OUT        (make systematics: BUILD=build, OUT=results/systematics)
# Each analysis is ngf-average on the 20 chains' parts -> ngf-fit -> ngf-compare --headline (the quoted
# numbers; A and the PDE RMS per family at A = 0.44); then ngf-systematics:
#   OUT/analysis.{tsv,md}  the baseline (the bundled profiles' analysis) against one analysis choice changed
#                          at a time: the shear-rate stencil (+-0.5, +-1.5 d; baseline +-1), the wall
#                          exclusion (5, 6 d; 4), the minimum strain (10, 50; 25), the grain size (flow,
#                          layer; paper), Phi unsmoothed (band 0; +-2 d), the wall surface (face; mean): variants.tsv;
#   OUT/windows.{tsv,md}   the whole window against its first half, its second half and the window started
#                          at a quarter (the strain rule scaled with the window: 12.5, 12.5, 18.75);
#   OUT/cost.tsv           the numbers from the first 1/8, 1/4, 1/2 and all of each chain's window (strain
#                          rule 25 throughout, as a user would run it) against the CPU hours they cost: each
#                          chain's ledger CPU times (steps before sampling + steps sampled) / all its steps
#                          (the steps from the chain's log.lammps, the sampled ones from the profile).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:?usage: run.sh BUILD OUT}" && pwd) out=${2:?usage: run.sh BUILD OUT}
mkdir -p "$out/headlines"
out=$(cd "$out" && pwd)
long=$root/data-samples/long
flows=$(for d in "$long"/*/parts/part-0001.bins.h5; do basename "$(dirname "$(dirname "$d")")"; done)
[ "$(echo "$flows" | wc -w)" = 20 ] || { echo "run.sh: expected the 20 long chains' parts in $long" >&2; exit 1; }
meta() { sed -n "s/^# $1 = //p" "$2" | head -n 1; }  # a "# key = value" line of a table

# analysis NAME LABEL FROM TO [ngf-average options]: the 20 profiles over the fraction FROM..TO of each
# chain's window (frames), their fit and comparison, and the headline OUT/headlines/NAME.headline.tsv
# labelled LABEL. The strain rule is 25 unless the options give one.
analysis() {
  local name=$1 label=$2 from=$3 to=$4
  shift 4
  local dir=$out/$name opts=("$@")
  [[ " $* " == *" --min-strain "* ]] || opts+=(--min-strain 25)
  mkdir -p "$dir"
  for f in $flows; do
    local range=()
    if [ "$name" != baseline ]; then
      local n=$(( $(meta averaged_first_frame "$out/baseline/$f.profile.tsv") + $(meta averaged_frames "$out/baseline/$f.profile.tsv") ))
      range=(--frames "$(awk -v n="$n" -v a="$from" -v b="$to" 'BEGIN {printf "%d:%d", a * n + 0.5, b * n + 0.5}')")
    fi
    local rc=0
    "$build/ngf-average" -q --check-equilibrium "${opts[@]}" "${range[@]}" "$long/$f"/parts/part-*.bins.h5 \
      -o "$dir/$f.profile.tsv" 2> "$dir/$f.log" || rc=$?
    # 3: an equilibrium check failed (the profile is written; ngf-fit leaves the flow out and says so)
    [ "$rc" = 0 ] || [ "$rc" = 3 ] || { cat "$dir/$f.log" >&2; exit 1; }
  done
  # a fit or comparison that cannot be made: its reason in OUT/NAME/failed, status 1 (the caller decides)
  rm -f "$dir/failed" "$out/headlines/$name.headline.tsv"
  "$build/ngf-fit" -q "$dir"/*.profile.tsv -o "$dir/parameters.tsv" --report "$dir/fit-report.md" 2> "$dir/fit.log" &&
    "$build/ngf-compare" -q --params "$dir/parameters.tsv" "$dir"/*.profile.tsv -o "$dir/summary.tsv" \
      --headline "$out/headlines/$name.headline.tsv" --label "$label" 2> "$dir/compare.log" ||
    { cat "$dir/fit.log" "$dir/compare.log" 2> /dev/null | tail -1 > "$dir/failed"; echo "systematics: $name: $(cat "$dir/failed")" >&2; return 1; }
  echo "systematics: $name" >&2
}

# the baseline first (the other analyses take its frame counts)
analysis baseline baseline 0 1
# one analysis choice at a time (variants.tsv)
variants=()
while IFS=$'\t' read -r -u 3 name options; do
  read -r -a opts <<<"$options"
  analysis "$name" "$name" 0 1 "${opts[@]}"
  variants+=("$out/headlines/$name.headline.tsv")
done 3< <(grep -v '^#' "$here/variants.tsv")
h=$out/headlines
"$build/ngf-systematics" -q "$h/baseline.headline.tsv" "${variants[@]}" \
  -o "$out/analysis.tsv" --report "$out/analysis.md"

# section 0: is it steady? the window's halves and a later start
analysis first-half first-half 0 0.5 --min-strain 12.5
analysis second-half second-half 0.5 1 --min-strain 12.5
analysis from-quarter from-quarter 0.25 1 --min-strain 18.75
"$build/ngf-systematics" -q "$h/baseline.headline.tsv" "$h"/{first-half,second-half,from-quarter}.headline.tsv \
  -o "$out/windows.tsv" --report "$out/windows.md"

# the cost: the first 1/8, 1/4, 1/2 of every window (all of it: the baseline), labelled by the CPU hours
cpu_hours() {  # FRACTION: the 20 chains' CPU hours up to that fraction of their sampled windows (ngf-study cost)
  local args=() f
  for f in $flows; do args+=(--chain "$long/$f" --profile "$out/baseline/$f.profile.tsv"); done
  "$build/ngf-study" cost --fraction "$1" "${args[@]}"
}
cost=()
: > "$out/cost-notes.md"
for x in 0.125 0.25 0.5; do
  c=$(cpu_hours "$x")
  if analysis "cost-$x" "$c" 0 "$x"; then
    cost+=("$h/cost-$x.headline.tsv")
  else  # too short to quote: said, not hidden
    echo "- $x of every window ($c CPU h): no headline: $(cat "$out/cost-$x/failed")" >> "$out/cost-notes.md"
  fi
done
# the whole window is the baseline, labelled by its CPU hours
"$build/ngf-compare" -q --params "$out/baseline/parameters.tsv" "$out/baseline"/*.profile.tsv -o /dev/null \
  --headline "$h/cost-1.headline.tsv" --label "$(cpu_hours 1)"
"$build/ngf-systematics" -q --series "${cost[@]}" "$h/cost-1.headline.tsv" -o "$out/cost.tsv"
echo "systematics: $out/analysis.md, $out/windows.md, $out/cost.tsv" >&2
