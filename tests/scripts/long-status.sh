#!/usr/bin/env bash
# scripts/long-status.sh on the committed long runs: a row per flow of flows.tsv, each finished chain's
# profile made from its parts (scale "long"), and the finished chutes' and gravity flows' targets met (they were when the
# chains finished: fv-45, fv-60, fv-75, fv-90 and p-90 27, 28, 26, 27 and 27 unflagged layers down to
# I = 9.9e-4, 9.2e-4, 1.0e-3, 8.2e-4 and 8.6e-4).
#   tests/scripts/long-status.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
fail() { echo "long-status: $*" >&2; exit 1; }
cd "$src"
rm -rf "$work" && mkdir -p "$work"
scripts/long-status.sh "$build" "$work" > "$work/report.md" || fail "the script failed"
flows=$(awk -F'\t' '!/^#/ && $1 != "name"' lammps-inputs/flows.tsv | wc -l)
rows=$(grep -cE '^\| [a-z]+-[^ ]+ \| (long|small) \|' "$work/report.md")
[ "$rows" -eq "$flows" ] || fail "$rows flow rows, expected $flows"
for d in data-samples/long/*/; do
  f=$(basename "$d")
  if [ -f "$d/.done" ]; then
    grep -qE "^\| $f \| long \|" "$work/report.md" || fail "$f is done but not reported from its long chain"
  fi
done
for f in chute-fv-45 chute-fv-60 chute-fv-75 chute-fv-90 chute-p-90; do
  [ -f "data-samples/long/$f/.done" ] || continue
  grep -qE "^- $f: 2[6-9] unflagged layers .*: met$" "$work/report.md" || fail "$f: $(grep "^- $f:" "$work/report.md")"
done
# the finished gravity chains met their span (when they finished: gravity-P1-V1 7 d, gravity-P1-V2 9.5 d,
# gravity-P1-V4 11.5 d, gravity-P2-V1 9.5 d; gravity-P1-V0.5 samples until 6 d, its span goal)
for f in gravity-P1-V0.5 gravity-P1-V1 gravity-P1-V2 gravity-P1-V4 gravity-P2-V1; do
  [ -f "data-samples/long/$f/.done" ] || continue
  grep -qE "^- $f: unflagged span [0-9.]+ d \(>= 6\): met$" "$work/report.md" || fail "$f: $(grep "^- $f:" "$work/report.md")"
done
grep -q "^- F = 0 at Φ = 0\.6[0-9]* ± 0\.00" "$work/report.md" || fail "no F zero with an error below 0.01"
# with every flow long, the dense end of F(Φ) is measured: at least 5 unflagged points at Φs >= 0.625
# with g·d/δv <= 0.3 (issue 14's target)
if [ "$(grep -cE '^\| [a-z]+-[^ ]+ \| long \|' "$work/report.md")" -eq "$flows" ]; then
  grep -qE "^- F\(Φ\) points with Φs ≥ 0\.625: [0-9]+, of them with g·d/δv ≤ 0\.3: [0-9]+ \(>= 5\): met$" "$work/report.md" ||
    fail "every flow long, but: $(grep '^- F(Φ) points' "$work/report.md")"
fi
# both halves fitted (a half whose w ends at 0, the corner limit, still has its zero), each within 0.002
# of the whole window's (measured: 0.6441 and 0.6446 against 0.6437, errors 0.0007-0.0008)
zero_re='0\.6[0-9]+ ± 0\.00[0-9]+( \(w at its bound 0: a corner\))?'
grep -qE "^- F = 0 from each half of the long windows: $zero_re \(first\), $zero_re \(second\)$" \
  "$work/report.md" || fail "no F zero from the halves: $(grep '^- F = 0 from' "$work/report.md")"
whole=$(sed -n 's/^- F = 0 at Φ = \(0\.[0-9]*\) ± .*/\1/p' "$work/report.md")
for h in $(grep '^- F = 0 from each half' "$work/report.md" | grep -oE '0\.6[0-9]+ ±' | tr -d ' ±'); do
  awk -v a="$h" -v b="$whole" 'BEGIN {d = a - b; exit !(d <= 0.002 && d >= -0.002)}' || fail "a half's F zero $h is more than 0.002 from the whole window's $whole"
done
# what the long scale buys: a row per family with long chains, CPU from their ledgers, and the total
n_long=$(grep -cE '^\| [a-z]+-[^ ]+ \| long \|' "$work/report.md")
grep -qE "^\| all \| $n_long \| [0-9]+\.[0-9]{2} \|" "$work/report.md" || fail "no 'what the long scale buys' total over $n_long long chains"
# the steadiness column: every long chain's profile has the check (n of m layers)
if grep -E '^\| [a-z]+-[^ ]+ \| long \|' "$work/report.md" | grep -vqE '\| [0-9]+ of [0-9]+(; creeping [-+][0-9.]+ \([0-9]+ of [0-9]+\))? \|$'; then
  fail "a long chain without the steadiness check: $(grep -E '^\| [a-z]+-[^ ]+ \| long \|' "$work/report.md" | head -3)"
fi
grep -q "^- b measured without the form, the slope of μ(I) through the [0-9]* (I <= 0.015) points: [0-9.]* ± " "$work/report.md" ||
  fail "no small-I slope of mu(I): $(grep '^- b measured' "$work/report.md")"
echo "long-status: $rows flows, $(grep -c '| long |' "$work/report.md") from long chains"
