#!/usr/bin/env bash
# The CPU ledger of the long chains: per flow the legs, CPU hours, the stage it stands at and the
# sampled parts; and the total. Reads every RUNROOT/FLOW/ledger.tsv (run-flow.sh writes one line per
# leg) and the flow's latest checkpoint state, and the ledgers of superseded runs (their data replaced by
# a rerun; the CPU was spent all the same): RUNROOT/superseded/FLOW.WHY.ledger.tsv (WHY without a dot;
# FLOW may have one). Markdown on stdout.
#   scripts/ledger.sh [RUNROOT]     (default data-samples/long; BUILD: the tools, build/)
set -euo pipefail
root=${1:-data-samples/long}
echo "| flow | legs | CPU h | wall h | stage now | parts sampled |"
echo "|---|---|---|---|---|---|"
# the sums are ngf-study ledger's (one row per ledger, then the total); this script lists the files and
# each chain's stage
build=${BUILD:-$(cd "$(dirname "$0")/.." && pwd)/build}
ledgers=() names=()
for l in "$root"/*/ledger.tsv; do [ -e "$l" ] && ledgers+=("$l") && names+=("$(basename "$(dirname "$l")")"); done
for l in "$root"/superseded/*.ledger.tsv; do [ -e "$l" ] && ledgers+=("$l") && names+=("superseded"); done
args=()
for l in "${ledgers[@]}"; do args+=(--chain "$l"); done
mapfile -t sums < <("$build/ngf-study" ledger "${args[@]}" | grep -v '^#')
for k in "${!ledgers[@]}"; do
  l=${ledgers[$k]}
  IFS=$'\t' read -r _ _ legs _ _ cpu wall _ <<<"${sums[$k]}"
  if [ "${names[$k]}" = superseded ]; then
    name=$(basename "$l" .ledger.tsv) flow=${name%.*} why=${name##*.}
    printf "| %s (superseded run: %s) | %d | %.2f | %.2f | superseded | - |\n" "$flow" "$why" "$legs" "$cpu" "$wall"
    continue
  fi
  d=$(dirname "$l") flow=${names[$k]}
  st=$(ls -r "$d"/chain/ckpt_*.state.lmp 2> /dev/null | head -1 || true)
  stage=$( [ -n "$st" ] && awk '$2 == "chain_stage" {print $4}' "$st" || echo 0)
  # a segment driver's state has no stage (run-incline.sh, run-annulus.sh): its last leg's end_stage in the ledger
  [ -n "$stage" ] && [ "$stage" != 0 ] || [ -z "$st" ] || stage=$(awk -F'\t' '!/^#/ && NF >= 8 {s = $7} END {print s}' "$l")
  case $stage in 1) s="packing" ;; 2) s="pressurise" ;; 3) s="set volume" ;; 4) s="pre-shear" ;; 5) s="sampling" ;; 6) s="done" ;; *) s="before its first checkpoint" ;; esac
  parts=$(find "$d/parts" -name "part-*.bins.h5" 2> /dev/null | wc -l)
  n_parts=$( [ -n "$st" ] && awk '$2 == "n_parts" {print $4}' "$st" || echo 0)
  [ -n "$n_parts" ] || n_parts="?"
  # a finished chain (its .done stamp) may have dropped its checkpoints: done, every part it sampled
  if [ -f "$d/.done" ]; then s="done" n_parts=$parts; fi
  printf "| %s | %d | %.2f | %.2f | %s | %d of %s |\n" "$flow" "$legs" "$cpu" "$wall" "$s" "$parts" "$n_parts"
done
IFS=$'\t' read -r _ _ _ _ _ total wall_total _ <<<"${sums[${#ledgers[@]}]}"
printf "| **total** | | **%.2f** | %.2f | | |\n" "$total" "$wall_total"
