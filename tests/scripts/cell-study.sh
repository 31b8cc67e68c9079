#!/usr/bin/env bash
# ctest cell-study: the cell study's verdicts (studies/cell/analyse.sh) on two made-up runs of the long
# chute-fv-90's own committed parts, whose answers are known without the script:
#   same: all 10 of the base's parts. Every shift is exactly 0, in the baseline and in the variant, so its
#         spread is 0 and nothing is resolved.
#   late: the base's parts 6-10 as a run of 5. It is compared with the base cut to its first 5 parts (the
#         cut), so its densest unflagged Phi_s and that value's shift and error are those of two profiles
#         ngf-average makes here directly, and the same under the variant (the spread is |shift_v - shift|);
#         core.md's bins are those two profiles' layers, the run's errors its delete-one-part jackknife.
# One analysis variant (Phi unsmoothed, which moves the densest Phi_s) keeps it to ~2 min.
#   tests/scripts/cell-study.sh ROOT BUILD TMP
set -euo pipefail
root=$1 build=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp/runs/same/parts" "$tmp/runs/late/parts" "$tmp/out"
base=$root/data-samples/long/chute-fv-90/parts
for k in $(seq 1 10); do ln -s "$base/$(printf 'part-%04d.bins.h5' "$k")" "$tmp/runs/same/parts/"; done
for k in $(seq 6 10); do ln -s "$base/$(printf 'part-%04d.bins.h5' "$k")" "$tmp/runs/late/parts/$(printf 'part-%04d.bins.h5' $((k - 5)))"; done
touch "$tmp/runs/same/.done"
printf 'id\tflow\tbase\tfactor\targs\n' > "$tmp/runs.tsv"
printf 'same\tchute-fv-90\tlong/chute-fv-90\tnone: its own parts\t\n' >> "$tmp/runs.tsv"
printf 'late\tchute-fv-90\tlong/chute-fv-90\ttime: parts 1-5 -> 6-10\t\n' >> "$tmp/runs.tsv"
printf 'phi-unsmoothed\t--phi-band 0\n' > "$tmp/variants.tsv"
CELL_RUNS=$tmp/runs.tsv CELL_DATA=$tmp/runs CELL_VARIANTS=$tmp/variants.tsv \
  "$root/studies/cell/analyse.sh" "$build" "$tmp/out" 2> "$tmp/analyse.log" || { cat "$tmp/analyse.log"; exit 1; }
v=$tmp/out/verdicts.md
fail=0
bad() { echo "cell-study: $*"; fail=1; }
# a verdict row's cells: 1 run, 2 parts, 3 quantity, 4 base, 5 run, 6 shift, 7 spread, 8 range, 9 verdict
cells() { awk -F' [|] ' -v r="$1" -v q="$2" 'index($1, "| " r " (") == 1 && index($3, q) == 1' "$v"; }

# same: every quantity measured, every shift +0, spread 0 over the one variant, none resolved
rows=$(awk -F' [|] ' 'index($1, "| same (") == 1' "$v" | wc -l)
[ "$rows" -ge 9 ] || bad "same: $rows verdict rows, expected the 9 of a chute"
while IFS= read -r row; do
  IFS='|' read -r _ _ parts q b r shift spread _ verdict _ <<<"$row"
  [ "$(echo $parts)" = 10 ] || bad "same, $q: compared over $parts parts, not 10"
  [ "$(echo $b)" = "$(echo $r)" ] || bad "same, $q: base $b, run $r"
  [[ $(echo $shift) == +0\ * || $(echo $shift) == +0 ]] || bad "same, $q: shift $shift, not +0"
  [[ $(echo $spread) == "0 (1)" || $(echo $spread) == "no variant measures it" ]] || bad "same, $q: spread $spread, not 0 (1)"
  [[ $verdict != *'**resolved**'* ]] || bad "same, $q: $verdict"
done < <(awk -F' [|] ' 'index($1, "| same (") == 1 && !/not measured on both/' "$v")

# late: the densest unflagged Phi_s of parts 1-5 and 6-10, each with its standard error, from ngf-average
densest() {
  awk -f "$root/tests/scripts/table.awk" -f <(printf '%s' '$col["flags"] == 0 && $col["packing_fraction_smoothed"] > m {m = $col["packing_fraction_smoothed"]; s = $col["packing_fraction_smoothed_se"]}
                                                    END {printf "%.10g %.10g\n", m, s}') "$1"
}
expect() {  # OPTIONS: the expected base, run and shift of the densest Phi_s under those ngf-average options
  local opts
  read -r -a opts <<<"$1"
  "$build/ngf-average" -q --check-equilibrium --min-strain 25 "${opts[@]}" "$base"/part-000{1,2,3,4,5}.bins.h5 -o "$tmp/early.profile.tsv" 2> /dev/null || [ $? = 3 ]
  "$build/ngf-average" -q --check-equilibrium --min-strain 25 "${opts[@]}" "$tmp/runs/late/parts"/part-*.bins.h5 -o "$tmp/late.profile.tsv" 2> /dev/null || [ $? = 3 ]
  read -r mb sb < <(densest "$tmp/early.profile.tsv")
  read -r mr sr < <(densest "$tmp/late.profile.tsv")
  echo "$mb $sb $mr $sr"
}
read -r mb sb mr sr < <(expect "")
read -r vb _ vr _ < <(expect "--phi-band 0")
row=$(cells late "the flow's densest unflagged Φs")
[ -n "$row" ] || bad "late: no row for the densest unflagged Phi_s"
IFS='|' read -r _ _ parts _ b r shift spread _ _ <<<"$row"
[ "$(echo $parts)" = 5 ] || bad "late: compared over $parts parts, not 5"
awk -v b="$b" -v r="$r" -v s="$shift" -v sp="$spread" -v mb="$mb" -v sb="$sb" -v mr="$mr" -v sr="$sr" -v vb="$vb" -v vr="$vr" '
  function num(x, k) {gsub(/^ +| +$/, "", x); split(x, a, / ± |[ ()]+/); return a[k] + 0}
  # (the cells print a value to 4 digits, a shift to 3, an error or a spread to 2)
  function near(x, y, rel, abs) {return (x - y)^2 <= (rel * y + abs)^2}
  BEGIN {
    d = mr - mb; e = sqrt(sb^2 + sr^2); spread = (vr - vb) - d; if (spread < 0) spread = -spread
    if (!(spread > 1e-4)) {print "late: the variant does not move the shift (" spread "): the spread goes untested"; bad = 1}
    if (!near(num(b, 1), mb, 0, 5e-5) || !near(num(b, 2), sb, 0.06, 0)) {print "late: base " b ", expected " mb " ± " sb; bad = 1}
    if (!near(num(r, 1), mr, 0, 5e-5) || !near(num(r, 2), sr, 0.06, 0)) {print "late: run " r ", expected " mr " ± " sr; bad = 1}
    if (!near(num(s, 1), d, 0.006, 1e-7) || !near(num(s, 2), e, 0.06, 0)) {print "late: shift " s ", expected " d " ± " e; bad = 1}
    if (!near(num(sp, 1), spread, 0.06, 1e-7)) {print "late: spread " sp ", expected " spread; bad = 1}
    exit bad}' || fail=1
# the cut is the base's first 5 parts, in flow.md with its own row
grep -q '^| long-chute-fv-90@5 | cut to 5 parts |' "$tmp/out/flow.md" || bad "flow.md has no row for the base cut to 5 parts"
grep -q '^| late | interim (5 parts) |' "$tmp/out/flow.md" || bad "flow.md: late is not interim with 5 parts"
grep -q '^| same | done |' "$tmp/out/flow.md" || bad "flow.md: same is not done"
# core.md, the dense end at equal Phi_s: for same, each bin's base and run cells alike, and some bins
rows=$(grep -c '^| same (10 parts) |' "$tmp/out/core.md" || true)
[ "$rows" -ge 3 ] || bad "core.md: $rows bins for same"
awk -F' [|] ' 'index($1, "| same (") == 1 && $3 != substr($4, 1, length($3)) {print "cell-study: core.md, same at " $2 ": " $3 " against " $4; bad = 1} END {exit bad}' "$tmp/out/core.md" || fail=1
# core.md for late: each bin's base and run cells from the two profiles above (parts 1-5 and 6-10), and the
# run's errors from its own delete-one-part jackknife, made here (parts 6-10, one left out each time)
for k in 1 2 3 4 5; do
  mapfile -t keep < <(ls "$tmp/runs/late/parts"/part-*.bins.h5 | sed "${k}d")
  "$build/ngf-average" -q --check-equilibrium --min-strain 25 --allow-gaps "${keep[@]}" -o "$tmp/late-jk$k.profile.tsv" 2> /dev/null || [ $? = 3 ]
done
read -r _ _ _ _ < <(expect "")  # (early.profile.tsv and late.profile.tsv of the baseline again)
awk -f "$root/tests/scripts/table.awk" -f <(printf '%s' '
  FILENAME != last {f++; last = FILENAME}
  # files: 1 early (the base), 2 late (the run), 3-7 the run with one part left out
  f <= 2 && (!$col["flags"] || $col["flags"] == FLAG_STRAIN) && $col["packing_fraction_smoothed"] >= 0.625 {
    b = int(($col["packing_fraction_smoothed"] - 0.625) / 0.0025); s[f, b] += $col["normalized_fluidity"]; c[f, b]++; u[f, b] += !$col["flags"]
    if (f == 2) bin_of[$col["layer"]] = b; if (b > bmax) bmax = b
    # (the pooled row: Phi_s 0.635-0.645)
    if ($col["packing_fraction_smoothed"] >= 0.635 && $col["packing_fraction_smoothed"] < 0.645) {
      s[f, "P"] += $col["normalized_fluidity"]; c[f, "P"]++; u[f, "P"] += !$col["flags"]; if (f == 2) pooled[$col["layer"]] = 1}}
  f >= 3 && ($col["layer"] in bin_of) {j[f, bin_of[$col["layer"]]] += $col["normalized_fluidity"]}
  f >= 3 && ($col["layer"] in pooled) {j[f, "P"] += $col["normalized_fluidity"]}
  function cellof(side, b,   m, t, q) {
    if (!c[side, b]) return ""
    if (side == 1) return sprintf("%.3f (%d of %d)", s[1, b] / c[1, b], u[1, b], c[1, b])
    m = 0; for (q = 3; q <= 7; q++) m += j[q, b] / c[2, b] / 5
    t = 0; for (q = 3; q <= 7; q++) t += (j[q, b] / c[2, b] - m)^2
    return sprintf("%.3f ± %.3f (%d of %d)", s[2, b] / c[2, b], sqrt(4 / 5 * t), u[2, b], c[2, b])}
  END {for (b = 0; b <= bmax; b++) if (c[1, b] || c[2, b]) print b "|" cellof(1, b) "|" cellof(2, b)
       if (c[1, "P"] && c[2, "P"]) print "pooled|" cellof(1, "P") "|" cellof(2, "P")}') \
  "$tmp/early.profile.tsv" "$tmp/late.profile.tsv" "$tmp"/late-jk{1,2,3,4,5}.profile.tsv > "$tmp/core.expected"
[ "$(wc -l < "$tmp/core.expected")" -ge 3 ] || bad "core.md: fewer than 3 bins expected for late"
grep -q '^pooled|' "$tmp/core.expected" || bad "core.md: no layers at Phi_s 0.635-0.645 on both sides of late (the pooled row goes untested)"
while IFS='|' read -r b eb er; do  # (a side with no layer in a bin: an empty cell)
  if [ "$b" = pooled ]; then lo="0.635"; er="$er; run − base"; else lo=$(awk -v b="$b" 'BEGIN {printf "%.4f", 0.625 + 0.0025 * b}'); fi
  row=$(awk -F' [|] ' -v lo="$lo" 'index($1, "| late (5 parts)") == 1 && index($2, lo "–") == 1' "$tmp/out/core.md")
  [ -n "$row" ] || { bad "core.md: late has no bin from $lo"; continue; }
  IFS='|' read -r _ _ _ cb cr _ <<<"$row"
  cb=$(echo $cb) cr=$(echo $cr)
  # the base's cell without its error (its jackknife is the cut's, tested through the run's), the run's whole
  [ "$(sed 's/ ± [0-9.]*//' <<<"$cb")" = "$eb" ] || bad "core.md, late from $lo: base $cb, expected $eb"
  [[ $cr == "$er"* && ( $b != pooled || $cr == *"run − base"*" ± "* ) ]] || bad "core.md, late from $lo: run $cr, expected $er"
  [ "$b" = pooled ] || [ "$cr" = "$er" ] || bad "core.md, late from $lo: run $cr, expected $er"
done < "$tmp/core.expected"
# the 20-flow numbers' shifts carry the jackknife's error (each side's headline with one part of the flow left
# out at a time), the PDE RMS too: judged, not "no statistical error"
for q in "PDE RMS, all" "A, chutes" "F's fitted zero"; do
  IFS='|' read -r _ _ _ _ _ _ shift _ _ verdict _ <<<"$(cells late "$q")"
  [[ $shift == *' ± '* && $verdict != *'not judged'* ]] || bad "late, $q: shift $shift, verdict $verdict (no jackknife error)"
done
# summary.md: a row per run
for r in same late; do grep -q "^| $r |" "$tmp/out/summary.md" || bad "summary.md has no row for $r"; done
# a second call keeps its analyses (nothing is made again) and writes the same tables
cp "$v" "$tmp/verdicts.first"
CELL_RUNS=$tmp/runs.tsv CELL_DATA=$tmp/runs CELL_VARIANTS=$tmp/variants.tsv \
  "$root/studies/cell/analyse.sh" "$build" "$tmp/out" 2> "$tmp/analyse2.log" || { cat "$tmp/analyse2.log"; exit 1; }
cmp -s "$v" "$tmp/verdicts.first" || bad "a second call wrote other verdicts"
[ "$fail" = 0 ] && echo "cell-study: the verdicts of the made-up runs are the known ones"
exit "$fail"
