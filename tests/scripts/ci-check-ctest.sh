#!/usr/bin/env bash
# scripts/ci-check-ctest.sh on made-up ctest logs against this build's suite: the full suite passed is
# accepted; one test fewer, a skipped test, a test not run, a failure, or no summary are refused.
# Usage: ci-check-ctest.sh SOURCE_DIR BUILD_DIR WORKDIR
set -euo pipefail
src=$1 build=$2 work=$3
mkdir -p "$work"
check=$src/scripts/ci-check-ctest.sh
n=$(cd "$build" && ctest -N | awk '/^Total Tests:/ {print $3}')
ne=$(cd "$build" && ctest -N -E 'lammps|^systematics$' | awk '/^Total Tests:/ {print $3}')
log() {  # log FILE RAN FAILED [EXTRA LINE] [CTEST LINE]
  { echo "${5:-cd build && ctest --output-on-failure -j 2}"; [ -n "${4:-}" ] && echo "$4"
    echo "$(( ($2 - $3) * 100 / $2 ))% tests passed, $3 tests failed out of $2"; } > "$1"
}
expect() {  # expect pass|fail NAME LOG
  if "$check" "$build" "$3" > "$work/out" 2>&1; then got=pass; else got=fail; fi
  [ "$got" = "$1" ] || { echo "ci-check-ctest: $2: expected $1, got $got:"; cat "$work/out"; exit 1; }
  echo "ok: $2 ($got)"
}
log "$work/full.log" "$n" 0;                                   expect pass "the full suite" "$work/full.log"
log "$work/fewer.log" "$((n - 1))" 0;                          expect fail "one test fewer" "$work/fewer.log"
log "$work/skip.log" "$n" 0 "123/$n Test #123: lammps.slurm-chain ....***Skipped   0.01 sec"
expect fail "a skipped test" "$work/skip.log"
log "$work/notrun.log" "$n" 0 "The following tests did not run:"; expect fail "tests not run" "$work/notrun.log"
log "$work/failed.log" "$n" 1;                                 expect fail "a failed test" "$work/failed.log"
echo "no summary" > "$work/none.log";                          expect fail "no summary" "$work/none.log"
log "$work/excl.log" "$ne" 0 "" 'cd build-asan && ctest --output-on-failure -j 2 -E "lammps|^systematics$"'
expect pass "the suite less the target's -E" "$work/excl.log"
log "$work/excl-fewer.log" "$((ne - 1))" 0 "" 'cd build-asan && ctest --output-on-failure -j 2 -E "lammps|^systematics$"'
expect fail "one fewer than the suite less -E" "$work/excl-fewer.log"
