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
# (OUTDIR/halves). Exit 0 whatever the targets say (it is a report; the numbers are the point). This script
# runs the tools and names files; the report's numbers are ngf-study long-status's.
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
    # (the profile's frames: its first averaged frame and how many, counted)
    first=$(sed -n 's/^# averaged_first_frame = //p' "$p") frames=$(sed -n 's/^# averaged_frames = //p' "$p")
    n=$((first + frames))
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

# the report: every number is ngf-study long-status's (src/study/long_status.hpp), from the plan of what
# was made above
plan=$out/status-plan.tsv
{
  echo "# study_plan = ngf-study-plan 1"
  for f in $flows; do
    if [ "$(cat "$out/$f.source")" = long ]; then
      printf 'status_flow\tlong\t%s\t%s\t%s\n' "$out/$f.profile.tsv" "$small/$f.profile.tsv" "$root/$f/ledger.tsv"
    else
      printf 'status_flow\tsmall\t%s\t-\t-\n' "$out/$f.profile.tsv"
    fi
  done
  printf 'status_fit\t%s\t%s\t%s\n' "$out/parameters.tsv" "$out/collapse.tsv" "$out/fit-report.md"
  printf 'status_half\tfirst\t%s\n' "${halves[0]}/parameters.tsv"
  printf 'status_half\tsecond\t%s\n' "${halves[1]}/parameters.tsv"
} > "$plan"
"$build/ngf-study" long-status "$plan"
