#!/usr/bin/env bash
# The CPU ledger of the long chains: per flow the legs, CPU hours, the stage it stands at and the
# sampled parts; and the total. Reads every RUNROOT/FLOW/ledger.tsv (run-flow.sh writes one line per
# leg) and the flow's latest checkpoint state, and the ledgers of superseded runs (their data replaced by
# a rerun; the CPU was spent all the same): RUNROOT/superseded/FLOW.WHY.ledger.tsv (WHY without a dot;
# FLOW may have one). Markdown on stdout.
#   scripts/ledger.sh [RUNROOT]     (default data-samples/long)
set -euo pipefail
root=${1:-data-samples/long}
echo "| flow | legs | CPU h | wall h | stage now | parts sampled |"
echo "|---|---|---|---|---|---|"
total=0 wall_total=0
# one ledger file: its legs, CPU and wall hours (into legs, cpu, wall), added to the totals
sum_ledger() {
  read -r legs cpu wall < <(awk -F'\t' '!/^#/ {n++; c += $10; w += $9} END {printf "%d %.3f %.3f\n", n, c / 3600, w / 3600}' "$1")
  total=$(awk -v a="$total" -v b="$cpu" 'BEGIN {print a + b}')
  wall_total=$(awk -v a="$wall_total" -v b="$wall" 'BEGIN {print a + b}')
}
for l in "$root"/*/ledger.tsv; do
  [ -e "$l" ] || continue
  d=$(dirname "$l") flow=$(basename "$(dirname "$l")")
  st=$(ls -r "$d"/chain/ckpt_*.state.lmp 2> /dev/null | head -1 || true)
  stage=$( [ -n "$st" ] && awk '$2 == "chain_stage" {print $4}' "$st" || echo 0)
  case $stage in 1) s="packing" ;; 2) s="pressurise" ;; 3) s="set volume" ;; 4) s="pre-shear" ;; 5) s="sampling" ;; 6) s="done" ;; *) s="before its first checkpoint" ;; esac
  parts=$(find "$d/parts" -name "part-*.bins.h5" 2> /dev/null | wc -l)
  n_parts=$( [ -n "$st" ] && awk '$2 == "n_parts" {print $4}' "$st" || echo 0)
  # a finished chain (its .done stamp) may have dropped its checkpoints: done, every part it sampled
  if [ -f "$d/.done" ]; then s="done" n_parts=$parts; fi
  sum_ledger "$l"
  printf "| %s | %d | %.2f | %.2f | %s | %d of %s |\n" "$flow" "$legs" "$cpu" "$wall" "$s" "$parts" "$n_parts"
done
for l in "$root"/superseded/*.ledger.tsv; do
  [ -e "$l" ] || continue
  name=$(basename "$l" .ledger.tsv) flow=${name%.*} why=${name##*.}
  sum_ledger "$l"
  printf "| %s (superseded run: %s) | %d | %.2f | %.2f | superseded | - |\n" "$flow" "$why" "$legs" "$cpu" "$wall"
done
printf "| **total** | | **%.2f** | %.2f | | |\n" "$total" "$wall_total"
