#!/usr/bin/env bash
# The incline study's CPU ledger (issue 32): every stopping test (studies/incline/data/hstop-*.tsv, the
# cpu_s column) and every steady run (studies/incline/data/steady.tsv), per angle and in total. Markdown on
# stdout. The deck's development and the ci tests before the first bracket (~0.2 CPU h, single runs of
# 15-190 s on 2026-12-17) were not logged and are not in it.
#   studies/incline/ledger.sh [DATA_DIR]
set -euo pipefail
dir=${1:-$(cd "$(dirname "$0")" && pwd)/data}
echo "| what | runs | CPU h |"
echo "|---|---|---|"
total=0
# (data/variants: the brackets under another criterion or cell, for the spread the protocol's choices give)
for f in "$dir"/hstop-*.tsv "$dir"/variants/hstop-*.tsv; do
  [ -e "$f" ] || continue
  read -r n cpu state < <(awk -F'\t' '!/^#/ && NF >= 6 {n++; c += $6} /^#h_stop/ {s = "closed"} END {printf "%d %.3f %s\n", n, c / 3600, (s ? s : "open")}' "$f")
  name=$(basename "$f" .tsv | sed 's/^hstop-//') variant=
  [[ $name == *-* ]] && variant=", ${name#*-}" name=${name%%-*}  # hstop-THETA-VARIANT: a variant's bracket
  printf '| h_stop bracket at %s degrees%s (%s) | %d tests | %.2f |\n' "$name" "$variant" "$state" "$n" "$cpu"
  total=$(awk -v a="$total" -v b="$cpu" 'BEGIN {print a + b}')
done
if [ -s "$dir/steady.tsv" ]; then
  # (a row of a chain is counted from the chain's own ledger, below)
  while IFS=$'\t' read -r theta n h _ _ _ _ cpu _ checks chain; do
    [ -z "${chain:-}" ] || continue
    if [ "$checks" = killed ]; then
      printf '| steady flow, %s degrees, %s grains (cut off by a session'"'"'s end: stop.sh) | 1 | %.2f |\n' "$theta" "$n" "$(awk -v c="$cpu" 'BEGIN {print c / 3600}')"
    else
      printf '| steady flow, %s degrees, %s grains (H = %.1f d) | 1 | %.2f |\n' "$theta" "$n" "$h" "$(awk -v c="$cpu" 'BEGIN {print c / 3600}')"
    fi
    total=$(awk -v a="$total" -v c="$cpu" 'BEGIN {print a + c / 3600}')
  done < <(awk -F'\t' '!/^#/' "$dir/steady.tsv")
fi
# the steady flows run as chains (lammps-inputs/run-incline.sh): every leg in their ledgers, done or not
for l in "${CHAINS:-$(cd "$dir/../../.." && pwd)/data-samples/incline/chains}"/*/ledger.tsv; do
  [ -e "$l" ] || continue
  c=$(dirname "$l")
  read -r legs cpu < <(awk -F'\t' '!/^#/ {n++; s += $10} END {printf "%d %.3f\n", n, s / 3600}' "$l")
  parts=$(find "$c/parts" -name 'part-*.bins.h5' | wc -l)
  state=$([ -f "$c/.done" ] && echo "done" || echo "running or stopped")
  printf '| steady flow %s, a chain (%s; %d sampled parts) | %d legs | %.2f |\n' "$(basename "$c")" "$state" "$parts" "$legs" "$cpu"
  total=$(awk -v a="$total" -v b="$cpu" 'BEGIN {print a + b}')
done
printf '| **total** | | **%.2f** |\n' "$total"
