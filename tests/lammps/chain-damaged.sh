#!/usr/bin/env bash
# A damaged checkpoint (issue 34): a ci run of planar-V1 stopped by SIGTERM in its second sampled part,
# then its newest restart file cut to 1000 bytes (a copy cut short) or one byte flipped (a disk fault).
# The next leg must see that the restart is not the one its state file's checksum names, set it aside,
# say so in the ledger, resume from the checkpoint before and finish with every frame once and the
# uninterrupted run's profile. Without the checksum (the flipped byte) LAMMPS may read a wrong state
# silently; without the fallback (the cut file) every later leg stops on "Unexpected end of file".
# Usage: chain-damaged.sh LAMMPS_INPUTS_DIR BUILD_DIR WORKDIR
set -euo pipefail
inputs=$1 build=$(cd "$2" && pwd) work=$3/chain-damaged
flow=planar-V1
fail() { echo "chain-damaged: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
export NGF_BIN=$build/ngf-bin
a=$work/uninterrupted b=$work/stopped
"$inputs/run-flow.sh" $flow ci "$a" > "$work/a.out" 2>&1 || { cat "$work/a.out"; fail "uninterrupted run failed"; }
# the state files carried a checksum (the finished chain dropped its checkpoints: LAMMPS logged each
# state's lines with the values substituted)
grep -Eq '^variable chain_restart_sha256 string [0-9a-f]{64}$' "$a/log.lammps" || fail "no checksum in the checkpoints' state files"

# stopped once part 1's layer data exist and part 2 has begun (waiting on the files, not on time)
"$inputs/run-flow.sh" $flow ci "$b" > "$work/b1.out" 2>&1 &
pid=$!
for _ in $(seq 1200); do
  [ -s "$b/parts/part-0001.bins.h5" ] && [ -s "$b/parts/dump.part-0002.txt.zst" ] && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.05
done
kill -TERM $pid
rc=0; wait $pid || rc=$?
[ $rc -eq 75 ] || { cat "$work/b1.out"; fail "stopped leg exited $rc, expected 75"; }
"$build/ngf-average" -q --min-strain 1 "$a"/parts/part-*.bins.h5 -o "$work/a.profile.tsv"

for damage in truncated flipped; do
  d=$work/$damage
  cp -a "$b" "$d"
  newest=$(ls -r "$d"/chain/ckpt_*.state.lmp | head -1)
  restart=${newest%.state.lmp}.restart.bin
  if [ $damage = truncated ]; then
    truncate -s 1000 "$restart"
  else  # one byte in the middle, complemented
    off=$(( $(stat -c %s "$restart") / 2 ))
    byte=$(od -An -tu1 -j "$off" -N1 "$restart" | tr -d ' ')
    printf "$(printf '\\%03o' $(( 255 - byte )))" | dd of="$restart" bs=1 seek="$off" conv=notrunc status=none
  fi
  "$inputs/run-flow.sh" $flow ci "$d" > "$work/$damage.out" 2>&1 || { cat "$work/$damage.out"; fail "$damage: the resumed leg failed"; }
  grep -q "^# checkpoint $(basename "${newest%.state.lmp}") damaged" "$d/ledger.tsv" || { cat "$d/ledger.tsv"; fail "$damage: not in the ledger"; }
  grep -q "damaged" "$work/$damage.out" || fail "$damage: not said on stderr"
  [ -e "${newest%.state.lmp}.restart.damaged" ] || fail "$damage: the damaged restart was not set aside"
  h5values() { h5dump -y -w 0 -A 0 -d "$2" "$1" | sed -n '/DATA {/,/}/p' | sed '1d;$d' | tr ',' ' '; }
  got=$(for f in "$d"/parts/part-*.bins.h5; do h5values "$f" /frames/timestep; done | tr -s ' \n' ' ' | sed 's/^ //; s/ $//')
  [ "$got" = "$(seq -s ' ' 0 2000 60000)" ] || fail "$damage: frames '$got'"
  "$build/ngf-average" -q --min-strain 1 "$d"/parts/part-*.bins.h5 -o "$work/$damage.profile.tsv"
  cmp <(grep -v '^#' "$work/a.profile.tsv") <(grep -v '^#' "$work/$damage.profile.tsv") || fail "$damage: profile differs from the uninterrupted one"
  echo "chain-damaged: $damage restart set aside, resumed from the checkpoint before: $(grep '^# checkpoint' "$d/ledger.tsv")"
done
echo "chain-damaged: pass"
