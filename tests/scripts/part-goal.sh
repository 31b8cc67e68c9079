#!/usr/bin/env bash
# lammps-inputs/part-goal.sh, the goal that ends a chain's sampling early, on the committed parts of
# the long planar-V0.12 (4 parts, 7040 d/V0, every one of its 36 inner layers past strain 25 over the
# four; none over the first part alone, 1920 d/V0) and, for the span goal, of the long gravity-P1-V1
# (8 parts, 14933 d/V0: unflagged span 7 d; 6 d over the first four, 7467 d/V0). Each row: flow, parts,
# MIN_WINDOW MIN_STRAIN MAX_SHORT MIN_SPAN_D, whether chain/goal_met must appear, and the reckoning it
# must log. First, table.awk's flag bits are checked against the C++'s.
#   tests/scripts/part-goal.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$(cd "$2" && pwd) work=$3
fail() { echo "part-goal: $*" >&2; exit 1; }
for f in planar-V0.12/parts/part-0004 gravity-P1-V1/parts/part-0008; do
  [ -f "$src/data-samples/long/$f.bins.h5" ] || fail "no committed $f.bins.h5 in data-samples/long"
done
# table.awk's flag bits are profile_format.hpp's
for b in wall strain grains; do
  cxx=$(sed -n "s/^ *flag_$b = \([0-9]*\),.*/\1/p" "$src/src/io/profile_format.hpp")
  awk_bit=$(grep -o "FLAG_${b^^} = [0-9]*" "$src/tests/scripts/table.awk" | awk '{print $3}')
  [ -n "$cxx" ] && [ "$cxx" = "$awk_bit" ] || fail "flag $b: profile_format.hpp has '$cxx', table.awk '$awk_bit'"
done
n=0
while IFS='|' read -r flow which window strain short span met log; do
  n=$((n + 1))
  rm -rf "$work" && mkdir -p "$work/chain" "$work/parts"
  for p in $which; do cp "$src/data-samples/long/$flow/parts/part-$p.bins.h5" "$work/parts/"; done
  (cd "$work" && "$src/lammps-inputs/part-goal.sh" "$build" "$window" "$strain" "$short" "$span" > chain/goal.log) ||
    fail "row $n: the script failed"
  got=$([ -f "$work/chain/goal_met" ] && echo yes || echo no)
  [ "$got" = "$met" ] || fail "row $n ($flow $which; $window $strain $short $span): goal met $got, expected $met; $(cat "$work/chain/goal.log")"
  grep -qF "$log" "$work/chain/goal.log" || fail "row $n: logged '$(cat "$work/chain/goal.log")', expected '$log'"
done <<'ROWS'
planar-V0.12|0001 0002 0003 0004|5000|25|0|0|yes|window 7040 d/V0 (goal 5000), inner layers 36, short of strain 0 (goal <= 0)
planar-V0.12|0001 0002 0003 0004|8000|25|0|0|no|window 7040 d/V0 (goal 8000)
planar-V0.12|0001|1000|25|0|0|no|window 1920 d/V0 (goal 1000), inner layers 36, short of strain 36 (goal <= 0)
planar-V0.12|0001|1000|25|36|0|yes|short of strain 36 (goal <= 36)
planar-V0.12|0001|1000|5|0|0|yes|short of strain 0 (goal <= 0)
gravity-P1-V1|0001 0002 0003 0004 0005 0006 0007 0008|14000|25|0|7|yes|window 14933 d/V0 (goal 14000), inner layers 36, unflagged span 7 d (goal >= 7)
gravity-P1-V1|0001 0002 0003 0004 0005 0006 0007 0008|14000|25|0|7.5|no|unflagged span 7 d (goal >= 7.5)
gravity-P1-V1|0001 0002 0003 0004 0005 0006 0007 0008|15000|25|0|6|no|window 14933 d/V0 (goal 15000)
gravity-P1-V1|0001 0002 0003 0004|1000|25|0|6.5|no|window 7467 d/V0 (goal 1000), inner layers 36, unflagged span 6 d (goal >= 6.5)
gravity-P1-V1|0001 0002 0003 0004|1000|25|0|6|yes|unflagged span 6 d (goal >= 6)
ROWS
# no parts yet: nothing to judge, no goal
rm -rf "$work" && mkdir -p "$work/chain"
(cd "$work" && "$src/lammps-inputs/part-goal.sh" "$build" 0 25 0) || fail "no parts: the script failed"
[ ! -f "$work/chain/goal_met" ] || fail "no parts, yet the goal is met"
echo "part-goal: $n rows and the empty chain pass"
