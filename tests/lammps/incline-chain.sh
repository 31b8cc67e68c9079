#!/usr/bin/env bash
# A steady incline flow as a chain (lammps-inputs/run-incline.sh, issue 32), at a ci scale (1000 grains
# on 10 d x 10 d, 24 degrees; 20 tau of approach in legs of 10 tau, then 2 sampled parts of 10 tau):
#   - an uninterrupted chain finishes (exit 0, .done), one ledger line per leg (stages 4, 4, 5, 5 -> 6),
#     its parts' frames once each, 0 ... 2 parts, the sampled time running on across the parts;
#   - every resumed leg's contact stress equals the writer's (CONTINUITY in each resumed leg's log);
#   - a chain stopped by SIGTERM in the middle of its first sampled part exits 75, says so in its
#     ledger, resumes to the end, and gives the uninterrupted chain's profile bit for bit;
#   - refusals: another chain in the directory (the lock), other arguments on resume, a bad THETA;
#   - a done chain called with a longer GOAL_TAU samples on to it (its frames running on);
#   - negative control: a chain whose resumed legs drop the contact history fails the continuity check.
# Usage: incline-chain.sh SOURCE_DIR BUILD_DIR WORKDIR
set -euo pipefail
src=$1 build=$(cd "$2" && pwd) work=$3
fail() { echo "incline-chain: $*"; exit 1; }
command -v lmp > /dev/null || { [ "${CI:-}" = true ] && fail "no lmp, and CI may not skip"; echo "incline-chain: SKIPPED: no lmp"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
export NGF_BIN=$build/ngf-bin APPROACH_TAU=20 PART_TAU=10 GOAL_TAU=20 PART_FRAMES=10
run=$src/lammps-inputs/run-incline.sh
a=$work/uninterrupted b=$work/stopped c=$work/no-history

"$run" 24 1000 "$a" > "$work/a.out" 2>&1 || { cat "$work/a.out"; fail "uninterrupted chain failed"; }
[ -f "$a/.done" ] || fail "no .done after the uninterrupted chain"
stages=$(awk -F'\t' '!/^#/ {printf "%s-%s ", $5, $7}' "$a/ledger.tsv")
[ "$stages" = "4-4 4-4 5-5 5-6 " ] || fail "ledger stages '$stages', expected 4-4 4-4 5-5 5-6"
h5values() { h5dump -y -w 0 -A 0 -d "$2" "$1" | sed -n '/DATA {/,/}/p' | sed '1d;$d' | tr ',' ' '; }
frames=$(for f in "$a"/parts/part-*.bins.h5; do h5values "$f" /frames/timestep; done | tr -s ' \n' ' ' | sed 's/^ //; s/ $//')
[ "$frames" = "$(seq -s ' ' 0 5000 100000)" ] || fail "frames '$frames', expected 0 5000 ... 100000"
n_cont=$(for l in "$a"/log.leg-00[2-4].lammps.zst; do zstd -dcq "$l"; done | grep -c '^CONTINUITY .*as written')
[ "$n_cont" -eq 3 ] || fail "$n_cont resumed legs checked their contact stress, expected 3"
"$build/ngf-average" -q --min-strain 0 "$a"/parts/part-*.bins.h5 -o "$work/a.profile.tsv"
# a finished chain called again says done
"$run" 24 1000 "$a" > "$work/a2.out" 2>&1 && grep -q ': done' "$work/a2.out" || fail "a done chain called again: $(cat "$work/a2.out")"

# the chain to stop: SIGTERM once its first sampled part's dump has grown 4 frames
"$run" 24 1000 "$b" > "$work/b1.out" 2>&1 &
pid=$!
for _ in $(seq 3000); do
  [ -s "$b/parts/dump.part-0001.txt.zst" ] && [ "$(zstd -dcq "$b/parts/dump.part-0001.txt.zst" 2> /dev/null | grep -c 'ITEM: TIMESTEP')" -ge 4 ] && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.1
done
# refused beside it: a second chain in the same directory
rc=0; NGF_CHAIN_LOCK_WAIT=0 "$run" 24 1000 "$b" > "$work/b-twice.out" 2>&1 || rc=$?
[ $rc -eq 2 ] && grep -q 'another run-incline.sh is running' "$work/b-twice.out" || fail "a second chain beside a running one: exit $rc, $(cat "$work/b-twice.out")"
kill -TERM $pid
rc=0; wait $pid || rc=$?
[ $rc -eq 75 ] || { cat "$work/b1.out"; fail "the stopped chain exited $rc, expected 75"; }
last=$(awk -F'\t' '!/^#/ {l = $0} END {print l}' "$b/ledger.tsv" | cut -f5,11)
[ "$last" = "5	143" ] || fail "the stopped leg's ledger line (start stage, exit): '$last', expected 5 and 143"
[ ! -e "$b/parts/part-0001.bins.h5" ] || fail "part 1 has layer data, but it was stopped half-way"
rc=0; "$run" 24 1000 "$b" -var box_x_d 12 > "$work/b-args.out" 2>&1 || rc=$?
[ $rc -eq 2 ] && grep -q 'keeps the arguments it started with' "$work/b-args.out" || fail "other arguments on resume: exit $rc, $(cat "$work/b-args.out")"
"$run" 24 1000 "$b" > "$work/b2.out" 2>&1 || { cat "$work/b2.out"; fail "the resumed chain failed"; }
"$build/ngf-average" -q --min-strain 0 "$b"/parts/part-*.bins.h5 -o "$work/b.profile.tsv"
cmp <(grep -v '^#' "$work/a.profile.tsv") <(grep -v '^#' "$work/b.profile.tsv") ||
  fail "the stopped and resumed chain's profile differs from the uninterrupted one"

rc=0; "$run" 24x 1000 "$work/bad" > "$work/bad.out" 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "THETA 24x: exit $rc"

# negative control: the resumed legs drop the contact history
rc=0; "$run" 24 1000 "$c" -var test_drop_history 1 > "$work/c.out" 2>&1 || rc=$?
[ $rc -eq 1 ] && grep -q 'is not the one written (contact history lost?)' "$work/c.out" ||
  fail "dropped contact history: exit $rc, $(cat "$work/c.out")"
# a done chain called with a longer goal samples on: one more part, the frames running on
GOAL_TAU=30 "$run" 24 1000 "$a" > "$work/a3.out" 2>&1 || { cat "$work/a3.out"; fail "extending the done chain failed"; }
frames=$(for f in "$a"/parts/part-*.bins.h5; do h5values "$f" /frames/timestep; done | tr -s ' \n' ' ' | sed 's/^ //; s/ $//')
[ "$frames" = "$(seq -s ' ' 0 5000 150000)" ] || fail "extended: frames '$frames', expected 0 5000 ... 150000"
grep -q '^# .*goal_tau 20 -> 30 (extended)' "$a/chain/plan" || fail "the extension is not in the plan"
echo "incline-chain: pass (uninterrupted and stopped-and-resumed chains give one profile; $n_cont resumed legs continuous)"
