#!/usr/bin/env bash
# Fails unless a ctest run's log shows every test of the suite run and passed: no "did not run" or
# skipped test, and as many tests as `ctest -N` lists for the build directory (minus the ones the make
# target excludes with -E, read from the log's own count). Usage: ci-check-ctest.sh BUILD_DIR LOG
set -euo pipefail
build=$1 log=$2
summary=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests failed out of [0-9]+' "$log" | tail -1) ||
  { echo "ci-check-ctest: no ctest summary in $log" >&2; exit 1; }
ran=$(awk '{print $NF}' <<<"$summary")
failed=$(awk '{print $4}' <<<"$summary")
[ "$failed" = 0 ] || { echo "ci-check-ctest: $failed tests failed ($log)" >&2; exit 1; }
if grep -qE 'The following tests did not run|\*\*\*Skipped|Not Run' "$log"; then
  echo "ci-check-ctest: tests skipped or not run ($log):" >&2
  grep -E '\*\*\*Skipped|Not Run|did not run' -A20 "$log" | grep -E '^\s+[0-9]+ - |Skipped|Not Run' >&2 || true
  exit 1
fi
# the suite's size: every registered test, less those the target excludes (its -E pattern, from the
# Makefile's ctest line as logged by make)
pattern=$(grep -oE 'ctest [^|]*-E "[^"]*"' "$log" | tail -1 | sed -E 's/.*-E "([^"]*)".*/\1/' | sed 's/\$\$/$/g' || true)
if [ -n "$pattern" ]; then
  total=$(cd "$build" && ctest -N -E "$pattern" | awk '/^Total Tests:/ {print $3}')
else
  total=$(cd "$build" && ctest -N | awk '/^Total Tests:/ {print $3}')
fi
[ "$ran" = "$total" ] || { echo "ci-check-ctest: ran $ran tests, the suite holds $total ($build)" >&2; exit 1; }
echo "ci-check-ctest: $ran of $total tests run and passed, none skipped ($log)"
