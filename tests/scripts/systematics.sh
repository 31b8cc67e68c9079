#!/usr/bin/env bash
# ctest systematics: the command behind docs/systematics.md (studies/systematics/run.sh) reproduces the
# bundled tables (data-samples/systematics) from the committed parts of the long chains, number for
# number (the provenance lines aside), and its baseline is the bundled long profiles' analysis.
#   tests/scripts/systematics.sh ROOT BUILD TMP
set -euo pipefail
root=$1 build=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp"
"$root/studies/systematics/run.sh" "$build" "$tmp" 2> "$tmp/run.log" || { cat "$tmp/run.log"; exit 1; }
# the tables compared number by number to 1e-8 relative (the PDE's Newton stops at a scaled residual of
# 1e-10, so the last digits follow the start and the compiler), the text lines as they are
same_table() {
  awk -F'\t' 'NR == FNR {if (!/^# ngf-/ && !/^# command:/) a[++n] = $0; next}
               !/^# ngf-/ && !/^# command:/ {
                 k++; if (k > n) {print "extra line " k; bad = 1; exit}
                 na = split(a[k], x, "\t"); nb = split($0, y, "\t")
                 if (na != nb) {print "line " k ": " na " fields, bundled " nb; bad = 1; next}
                 for (i = 1; i <= na; i++) if (x[i] != y[i]) {
                   if (x[i] ~ /^[-+0-9.e]+$/ && y[i] ~ /^[-+0-9.e]+$/ && (x[i] - y[i])^2 <= 1e-16 * (x[i]^2 + y[i]^2 + 1e-300)) continue
                   print "line " k ", field " i ": " y[i] ", bundled " x[i]; bad = 1
                 }
               }
               END {if (k != n) {print k " lines, bundled " n; bad = 1}; exit bad}' "$1" "$2"
}
fail=0
for f in analysis.tsv windows.tsv cost.tsv cost-notes.md; do
  if ! same_table "$root/data-samples/systematics/$f" "$tmp/$f" > "$tmp/$f.diff"; then
    echo "systematics: $f differs from the bundled one (make bundle-systematics after a change that moves it):"
    head -20 "$tmp/$f.diff"
    fail=1
  fi
done
for p in "$root"/data-samples/profiles-long/*.profile.tsv; do
  f=$(basename "$p")
  diff <(grep -v '^#' "$p") <(grep -v '^#' "$tmp/baseline/$f") > /dev/null || { echo "systematics: baseline $f is not the bundled profile"; fail=1; }
done
[ "$fail" = 0 ] && echo "systematics: the bundled tables are reproduced"
exit "$fail"
