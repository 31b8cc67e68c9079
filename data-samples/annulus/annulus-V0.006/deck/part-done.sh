#!/usr/bin/env bash
# Run by in.flow (through -var part_hook) after sampled part N is closed, in the run's directory:
#   part-done.sh N GOAL_WINDOW_DV0 GOAL_MIN_STRAIN GOAL_MAX_SHORT [GOAL_MIN_SPAN_D]
# Turns parts/dump.part-N.txt.zst into layer data parts/part-N.bins.h5 with the ngf-bin named in
# chain/ngf-bin (written by run-flow.sh from NGF_BIN), removes the dump, then, if GOAL_WINDOW_DV0 > 0,
# runs the goal check (part-goal.sh), which creates chain/goal_met when sampling may stop. Any failure stops the chain
# (chain/hook_failed; in.flow quits on it) rather than leaving a part without its layer data.
set -euo pipefail
n=$(printf '%04d' "$1")
fail() { echo "part-done.sh: part $n: $*" > chain/hook_failed; echo "part-done.sh: part $n: $*" >&2; exit 1; }
bin=$(cat chain/ngf-bin)
meta=$(ls meta.*.txt 2>/dev/null | head -1)
[ -n "$meta" ] || fail "no meta.FLOW.txt"
dump=parts/dump.part-$n.txt.zst
[ -s "$dump" ] || fail "no $dump"
"$bin" --quiet --meta "$meta" "$dump" -o "parts/part-$n.bins.h5" 2> "parts/part-$n.ngf-bin.log" ||
  fail "ngf-bin failed: $(tail -1 "parts/part-$n.ngf-bin.log")"
rm -f "parts/part-$n.ngf-bin.log"
# NGF_KEEP_DUMPS (run-flow.sh): the dump kept beside, for binning again with other settings
if [ -e chain/keep-dumps ]; then mkdir -p parts/kept && mv "$dump" parts/kept/; else rm -f "$dump"; fi
if awk -v w="${2:-0}" 'BEGIN {exit !(w > 0)}'; then
  "$(dirname "$0")/part-goal.sh" "$(dirname "$bin")" "$2" "$3" "${4:-0}" "${5:-0}" > chain/goal.log 2>&1 ||
    fail "goal check failed: $(tail -1 chain/goal.log)"
fi
