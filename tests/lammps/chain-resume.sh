#!/usr/bin/env bash
# Kill and resume (issue 14): a ci run of planar-V1 stopped by SIGTERM in the middle of its second
# sampled part and resumed must give what an uninterrupted run gives:
#   - the stopped leg exits 75 and its ledger line says where it stopped; the resumed leg finishes;
#   - every frame 0, 2000, ..., 60000 once, none missing or repeated;
#   - across the restart the summed contact sigma_xz and sigma_zz, the top wall's height and its
#     pressure computed from the restored state equal the writer's (run-flow.sh checks this after every
#     leg; here it must have been applied to the resumed boundary);
#   - the resumed profile equals the uninterrupted one (LAMMPS restores the state bit for bit);
#   - negative controls: resuming with the contact history dropped fails that check, and resuming with
#     another newton setting than the one that wrote the restart is refused.
# Usage: chain-resume.sh LAMMPS_INPUTS_DIR BUILD_DIR WORKDIR
set -euo pipefail
inputs=$1 build=$(cd "$2" && pwd) work=$3/chain-resume
flow=planar-V1
fail() { echo "chain-resume: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
export NGF_BIN=$build/ngf-bin
a=$work/uninterrupted b=$work/resumed c=$work/newton-off

"$inputs/run-flow.sh" $flow ci "$a" > "$work/a.out" 2>&1 || { cat "$work/a.out"; fail "uninterrupted run failed"; }

# the run to stop: SIGTERM once part 1's layer data exist and part 2 has run for a while
"$inputs/run-flow.sh" $flow ci "$b" > "$work/b1.out" 2>&1 &
pid=$!
for _ in $(seq 600); do
  [ -s "$b/parts/part-0001.bins.h5" ] && [ -s "$b/parts/dump.part-0002.txt.zst" ] && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.1
done
[ -s "$b/parts/part-0001.bins.h5" ] || fail "part 1 never appeared"
sleep 1.5
kill -TERM $pid
rc=0; wait $pid || rc=$?
[ $rc -eq 75 ] || { cat "$work/b1.out"; fail "stopped leg exited $rc, expected 75"; }
read -r end_stage end_part leg_rc < <(awk -F'\t' '$1 == "leg-001" {print $7, $8, $11}' "$b/ledger.tsv")
[ "$end_stage" = 5 ] && [ "$end_part" = 2 ] && [ "$leg_rc" != 0 ] ||
  fail "ledger: leg 1 ended at stage $end_stage part $end_part exit $leg_rc, expected stage 5 part 2, non-zero"
[ ! -e "$b/parts/part-0002.bins.h5" ] || fail "part 2 has layer data although it was stopped"
cp -a "$b" "$c"
cp -a "$b" "$work/dropped"

"$inputs/run-flow.sh" $flow ci "$b" > "$work/b2.out" 2>&1 || { cat "$work/b2.out"; fail "resumed leg failed"; }
[ "$(awk -F'\t' '!/^#/' "$b/ledger.tsv" | wc -l)" -eq 2 ] || fail "ledger should hold 2 legs"
grep -q "^MEAN_TOP_WALL_PRESSURE .* parts 3$" "$b/log.lammps" || fail "no wall pressure over 3 parts in log.lammps"
# a finished chain keeps one log (both legs in it) and its deck packed
[ "$(grep -c '^LAMMPS (' "$b/log.lammps")" -eq 2 ] || fail "log.lammps should hold both legs' logs"
! ls "$b"/log.leg-*.lammps > /dev/null 2>&1 || fail "the legs' logs are kept beside log.lammps"
[ ! -d "$b/deck" ] && zstd -dc "$b/deck.tar.zst" | tar -t | grep '^deck/in.flow$' > /dev/null || fail "the deck is not packed into deck.tar.zst"

# frames, from the parts' layer data
h5values() { h5dump -y -w 0 -A 0 -d "$2" "$1" | sed -n '/DATA {/,/}/p' | sed '1d;$d' | tr ',' ' '; }
got=$(for f in "$b"/parts/part-*.bins.h5; do h5values "$f" /frames/timestep; done | tr -s ' \n' ' ' | sed 's/^ //; s/ $//')
want=$(seq -s ' ' 0 2000 60000)
[ "$got" = "$want" ] || fail "frames: got '$got', expected '$want'"
echo "chain-resume: frames 0..60000 every 2000, once each"
# the continuity check covered the restart of the resumed leg (step 20000, part 2): two records
n=$(awk '$1 == 2 && $2 == 20000' "$b/parts/continuity.txt" | wc -l)
[ "$n" -ge 3 ] || fail "continuity records at the restart: $n (expected closed + resumed in the stopped leg + resumed)"
awk '$1 == 2 && $2 == 20000 {print "chain-resume: step 20000 " $3 ": sum sigma_xz " $4 ", sum sigma_zz " $5 ", wall " $6 " m, " $7 " Pa"}' "$b/parts/continuity.txt"

# the resumed profile against the uninterrupted one (ci runs: strain ~4 over the window)
"$build/ngf-average" -q --min-strain 1 "$a"/parts/part-*.bins.h5 -o "$work/a.profile.tsv"
"$build/ngf-average" -q --min-strain 1 "$b"/parts/part-*.bins.h5 -o "$work/b.profile.tsv"
cmp <(grep -v '^#' "$work/a.profile.tsv") <(grep -v '^#' "$work/b.profile.tsv") ||
  fail "resumed profile differs from the uninterrupted one"
echo "chain-resume: resumed profile identical to the uninterrupted one ($(grep -vc '^#' "$work/a.profile.tsv") layers)"

# negative control: the contact history dropped on resume must fail the continuity check
printf '%s\n' -var test_drop_history 1 > "$work/dropped/chain/args"
rc=0; "$inputs/run-flow.sh" $flow ci "$work/dropped" > "$work/dropped.out" 2>&1 || rc=$?
[ $rc -eq 1 ] && grep -q "not the one written" "$work/dropped.out" ||
  { cat "$work/dropped.out"; fail "a resume without contact history was not caught (exit $rc)"; }
echo "chain-resume: dropped history caught: $(grep -m1 'sum sigma' "$work/dropped/chain/continuity.err")"

# resuming with another newton setting is refused, with the reason
printf '%s\n' -var newton off > "$c/chain/args"
rc=0; "$inputs/run-flow.sh" $flow ci "$c" > "$work/c.out" 2>&1 || rc=$?
[ $rc -eq 2 ] || [ $rc -eq 1 ] || { cat "$work/c.out"; fail "resume with newton off exited $rc"; }
grep -q "written with newton on; resuming with newton off" "$work/c.out" || { cat "$work/c.out"; fail "no newton message"; }
echo "chain-resume: newton off refused: $(grep -m1 newton "$work/c.out")"
echo "chain-resume: pass"
