#!/usr/bin/env bash
# run-flow.sh's arguments reach LAMMPS in the order that lets the caller's -var override the scale's
# per-flow knobs (scale-long.flows.tsv): LAMMPS keeps the first definition of an index variable. A
# stand-in lmp on the PATH records its arguments and fails, so the leg stops at once (exit 75).
#   tests/lammps/run-flow-args.sh LAMMPS_INPUTS WORK_DIR
set -euo pipefail
inputs=$1 work=$2
fail() { echo "run-flow-args: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work/bin"
printf '#!/bin/sh\nprintf "%%s\\n" "$@" > "%s/args"\nexit 1\n' "$work" > "$work/bin/lmp" && chmod +x "$work/bin/lmp"
# planar-V0.12's row sets frames 200 and sample_window_dv0 8000
grep -qP '^planar-V0.12\t.*-var frames 200' "$inputs/scale-long.flows.tsv" || fail "planar-V0.12's row no longer sets frames"
rc=0
PATH="$work/bin:$PATH" "$inputs/run-flow.sh" planar-V0.12 long "$work/out" 1 -var frames 7 > "$work/run.log" 2>&1 || rc=$?
[ "$rc" -eq 75 ] || fail "exit $rc, expected 75 (a stopped leg): $(cat "$work/run.log")"
first() { awk -v k="$1" 'prev == "-var" && $0 == k {getline; print; exit} {prev = $0}' "$work/args"; }
[ "$(first frames)" = 7 ] || fail "the first -var frames is $(first frames), expected the caller's 7"
[ "$(first sample_window_dv0)" = 8000 ] || fail "the row's sample_window_dv0 did not reach LAMMPS: $(first sample_window_dv0)"
echo "run-flow-args: the caller's -var comes first and wins"
