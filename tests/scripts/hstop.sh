#!/usr/bin/env bash
# ctest hstop-bisection: studies/incline/hstop.sh over a stand-in lmp whose layer stops below a known
# threshold (H = n_grains/100 d; it stops below 1234 grains, and a layer of 1116 is undecided at its first,
# 300 tau run): the bisection asks ngf-study bracket what to run, reruns the undecided layer twice as long,
# closes within the tolerance around the threshold, and a second call on the same file runs nothing.
#   tests/scripts/hstop.sh ROOT BUILD TMP
set -euo pipefail
root=$1 build=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp/bin"
cat > "$tmp/bin/lmp" <<'LMP'
#!/usr/bin/env bash
n="" log="" steps="" per_tau=""
while [ $# -gt 0 ]; do
  case $1 in
    -var) case $2 in n_grains) n=$3 ;; steps_flow) steps=$3 ;; esac; shift 3 ;;
    -log) log=$2; shift 2 ;;
    *) shift ;;
  esac
done
echo "$n $steps" >> "$(dirname "$0")/calls"
h=$(awk -v n="$n" 'BEGIN {printf "%.3f", n / 100}')
if [ "$n" = 1116 ] && [ "$(grep -c '^1116 ' "$(dirname "$0")/calls")" = 1 ]; then r=UNDECIDED
elif [ "$n" -lt 1234 ]; then r=STOPPED; else r=FLOWING; fi
echo "$r after 300 tau H_d $h" > "$log"
LMP
chmod +x "$tmp/bin/lmp"
out=$tmp/hstop-23.tsv
PATH=$tmp/bin:$PATH BUILD=$build "$root/studies/incline/hstop.sh" 23 500 1500 "$out" 1 > "$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
fail=0
bad() { echo "hstop-bisection: $*"; fail=1; }
line=$(grep '^#h_stop' "$out") || bad "no #h_stop line in $out"
IFS=$'\t' read -r _ theta lo hi mid half <<<"$line"
[ "$theta" = 23 ] || bad "theta $theta"
awk -v a="$lo" -v b="$hi" 'BEGIN {exit !(a < 12.34 && b >= 12.34 && b - a <= 1)}' || bad "the bracket $lo..$hi d does not hold the threshold 12.34 d within 1 d"
# the undecided layer ran twice, the second time twice as long (300 -> 600 tau)
grep -q $'\t1116\t11.160\tundecided\t300\t' "$out" || bad "the layer of 1116 grains was not undecided at 300 tau"
grep -q $'\t1116\t11.160\tstopped\t600\t' "$out" || bad "the layer of 1116 grains was not run again for 600 tau"
tests=$(grep -vc '^#' "$out")
# a second call on the closed file runs no test and appends nothing
cp "$out" "$tmp/first.tsv"
before=$(wc -l < "$tmp/bin/calls")
PATH=$tmp/bin:$PATH BUILD=$build "$root/studies/incline/hstop.sh" 23 500 1500 "$out" 1 > "$tmp/log2" 2>&1 || { cat "$tmp/log2"; exit 1; }
[ "$(wc -l < "$tmp/bin/calls")" = "$before" ] || bad "a second call on the closed file ran lmp"
cmp -s "$out" "$tmp/first.tsv" || bad "a second call on the closed file changed it"
[ "$before" = "$tests" ] || bad "$before lmp runs for $tests tests"
# a bisection cut off (its last test removed) resumes where it was: one more run, the same bracket
grep -v '^#h_stop' "$tmp/first.tsv" | sed '$d' > "$tmp/cut.tsv"
PATH=$tmp/bin:$PATH BUILD=$build "$root/studies/incline/hstop.sh" 23 500 1500 "$tmp/cut.tsv" 1 > /dev/null 2>&1 || bad "the resumed bisection failed"
[ "$(wc -l < "$tmp/bin/calls")" = $((before + 1)) ] || bad "the resumed bisection ran $(( $(wc -l < "$tmp/bin/calls") - before )) tests, not 1"
[ "$(grep '^#h_stop' "$tmp/cut.tsv")" = "$line" ] || bad "the resumed bisection closed elsewhere: $(grep '^#h_stop' "$tmp/cut.tsv")"
# a thick end that stops is refused, naming the file
rc=0; PATH=$tmp/bin:$PATH BUILD=$build "$root/studies/incline/hstop.sh" 23 500 1100 "$tmp/bad.tsv" 1 > "$tmp/bad.log" 2>&1 || rc=$?
[ "$rc" != 0 ] && grep -q "bad.tsv: the thick end did not flow" "$tmp/bad.log" || bad "a thick end that stopped: exit $rc, $(cat "$tmp/bad.log")"
[ "$fail" = 0 ] && echo "hstop-bisection: closed at $lo..$hi d around 12.34 d in $tests tests"
exit "$fail"
