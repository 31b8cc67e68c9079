#!/usr/bin/env bash
# The incline study's CPU ledger (issue 32): every stopping test (studies/incline/data/hstop-*.tsv, the
# cpu_s column) and every steady run (studies/incline/data/steady.tsv), per angle and in total. Markdown on
# stdout. The deck's development and the ci tests before the first bracket (~0.2 CPU h, single runs of
# 15-190 s on 2026-12-17) were not logged and are not in it.
#   studies/incline/ledger.sh [DATA_DIR]     (BUILD: the tools, build/; CHAINS: the steady chains)
set -euo pipefail
dir=${1:-$(cd "$(dirname "$0")" && pwd)/data}
echo "| what | runs | CPU h |"
echo "|---|---|---|"
# the sums are ngf-study ledger's: one row per bracket file, steady-run row and chain, then the total
build=${BUILD:-$(cd "$(dirname "$0")/../.." && pwd)/build}
chains=${CHAINS:-$(cd "$dir/../../.." && pwd)/data-samples/incline/chains}
args=()
# (data/variants: the brackets under another criterion or cell, for the spread the protocol's choices give)
for f in "$dir"/hstop-*.tsv "$dir"/variants/hstop-*.tsv; do [ -e "$f" ] && args+=(--brackets "$f"); done
[ -s "$dir/steady.tsv" ] && args+=(--steady "$dir/steady.tsv")
# the steady flows run as chains (lammps-inputs/run-incline.sh): every leg in their ledgers, done or not
for l in "$chains"/*/ledger.tsv; do [ -e "$l" ] && args+=(--chain "$l"); done
while IFS=$'\t' read -r what source runs _ _ cpu _ state; do
  case $what in
    brackets)
      name=$(basename "$source" .tsv | sed 's/^hstop-//') variant=
      [[ $name == *-* ]] && variant=", ${name#*-}" name=${name%%-*}  # hstop-THETA-VARIANT: a variant's bracket
      printf '| h_stop bracket at %s degrees%s (%s) | %d tests | %.2f |\n' "$name" "$variant" "$state" "$runs" "$cpu" ;;
    steady)
      read -r theta n h <<<"$source"
      if [ "$state" = killed ]; then
        printf '| steady flow, %s degrees, %s grains (cut off by a session'"'"'s end: stop.sh) | 1 | %.2f |\n' "$theta" "$n" "$cpu"
      else
        printf '| steady flow, %s degrees, %s grains (H = %.1f d) | 1 | %.2f |\n' "$theta" "$n" "$h" "$cpu"
      fi ;;
    chain)
      c=$(dirname "$source")
      parts=$(find "$c/parts" -name 'part-*.bins.h5' | wc -l)
      st=$([ -f "$c/.done" ] && echo "done" || echo "running or stopped")
      printf '| steady flow %s, a chain (%s; %d sampled parts) | %d legs | %.2f |\n' "$(basename "$c")" "$st" "$parts" "$runs" "$cpu" ;;
    total) printf '| **total** | | **%.2f** |\n' "$cpu" ;;
  esac
done < <("$build/ngf-study" ledger "${args[@]}" | grep -v '^#')
