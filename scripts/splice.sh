#!/usr/bin/env bash
# Replaces what lies between a file's markers "<!-- NAME ... -->" and "<!-- /NAME ... -->" with standard
# input (make ledger, make long-status: each table into its README): splice.sh NAME FILE. The file is
# replaced whole, or not at all (no markers: an error, the file untouched).
set -euo pipefail
name=${1:?usage: splice.sh NAME FILE < TEXT} file=${2:?usage: splice.sh NAME FILE < TEXT}
# (a marker is its name whole: "<!-- ledger" is not "<!-- ledger-x")
grep -Eq "^<!-- $name([^A-Za-z0-9_-]|$)" "$file" && grep -Eq "^<!-- /$name([^A-Za-z0-9_-]|$)" "$file" ||
  { echo "splice.sh: $file has no <!-- $name --> and <!-- /$name --> markers" >&2; exit 1; }
text=$file.splice-text.$$ tmp=$file.splice.$$
trap 'rm -f "$text" "$tmp"' EXIT
cat > "$text"
awk -v n="$name" -v text="$text" 'function marks(s) {return index($0, s) == 1 && substr($0, length(s) + 1, 1) !~ /[A-Za-z0-9_-]/}
     FILENAME == text {t = t $0 "\n"; next}
     marks("<!-- " n) {print; printf "%s", t; skip = 1; next}
     marks("<!-- /" n) {skip = 0} !skip' "$text" "$file" > "$tmp"
mv "$tmp" "$file"
