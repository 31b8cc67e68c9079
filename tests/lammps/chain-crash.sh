#!/usr/bin/env bash
# A crash, not a stop (issue 34): SIGKILL gives no leg a chance to tidy up (the machine gone, the OOM
# killer, a scheduler's hard kill). A ci run of planar-V1 (NGF_BIN set, as the resume test runs it) is
# killed three ways, each waiting on an event, never on a sleep:
#   lmp-mid-part      lmp alone, half-way through part 2 (its dump grown by 5 of its 10 frames);
#   lmp-in-checkpoint lmp alone, inside a checkpoint's write: its restart written, its state file not
#                     (in.flow waits there on a FIFO the test reads: -var test_checkpoint_hook 1);
#   wrapper-and-lmp   run-flow.sh's whole process group, at the same point as the first.
# Then the chain is resumed (run-flow.sh called again until it is done) and must give every frame once,
# the uninterrupted run's profile, and redo at most one restart interval: the steps between the last
# step the killed leg logged or dumped (its log in log.lammps, its partial dump) and the first step the
# resumed leg ran (log.lammps).
# Usage: chain-crash.sh LAMMPS_INPUTS_DIR BUILD_DIR WORKDIR
set -euo pipefail
inputs=$1 build=$(cd "$2" && pwd) work=$3/chain-crash
flow=planar-V1
fail() { echo "chain-crash: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
export NGF_BIN=$build/ngf-bin
restart_every=$(awk '$1 == "variable" && $2 == "restart_every" {print $4}' "$inputs/scale-ci.lmp")
a=$work/uninterrupted
"$inputs/run-flow.sh" $flow ci "$a" > "$work/a.out" 2>&1 || { cat "$work/a.out"; fail "uninterrupted run failed"; }
"$build/ngf-average" -q --min-strain 1 "$a"/parts/part-*.bins.h5 -o "$work/a.profile.tsv"

lmp_of() {  # the lmp running in directory $1
  local p
  for p in $(pgrep -x lmp || true); do
    [ "$(readlink "/proc/$p/cwd" 2> /dev/null)" = "$1" ] && { echo "$p"; return 0; }
  done
  return 1
}
# waits (on files, polling every 20 ms) until part 1's layer data exist and part 2's dump has begun
wait_mid_part() {
  local d=$1 pid=$2
  for _ in $(seq 6000); do
    [ -s "$d/parts/part-0001.bins.h5" ] && [ -s "$d/parts/dump.part-0002.txt.zst" ] && return 0
    kill -0 "$pid" 2> /dev/null || return 1
    sleep 0.02
  done
  return 1
}
# waits until part 2's dump has grown 5 times (LAMMPS flushes a dump after each frame; a part is 10
# frames): half-way through the part
wait_deeper() {
  local d=$1 pid=$2 f=$1/parts/dump.part-0002.txt.zst size last=0 grown=0
  for _ in $(seq 30000); do
    size=$(stat -c %s "$f" 2> /dev/null || echo 0)
    if [ "$size" -gt "$last" ]; then grown=$((grown + 1)); last=$size; fi
    [ $grown -ge 5 ] && return 0
    kill -0 "$pid" 2> /dev/null || return 1
    sleep 0.01
  done
  return 1
}
# the last timestep in a (partial) zstd dump
last_dumped() { { zstd -dcq "$1" 2> /dev/null || true; } | awk 'p {s = $1; p = 0} /^ITEM: TIMESTEP/ {p = 1} END {print s + 0}'; }
# the first and last thermo steps of each leg's section of a finished chain's log.lammps
leg_steps() {
  awk '/^LAMMPS \(/ {leg++} /^ *Step / {on = 1; next} /^Loop time/ {on = 0}
       on && $1 ~ /^[0-9]+$/ {if (!(leg in first)) first[leg] = $1; last[leg] = $1}
       END {for (l = 1; l <= leg; l++) print l, first[l], last[l]}' "$1"
}

for mode in lmp-mid-part lmp-in-checkpoint wrapper-and-lmp; do
  d=$work/$mode
  mkdir -p "$d"
  d=$(cd "$d" && pwd)
  extra=()
  [ $mode = lmp-in-checkpoint ] && extra=(-var test_checkpoint_hook 1)
  # its own process group, so that the whole leg can be killed at once
  setsid "$inputs/run-flow.sh" $flow ci "$d" 1 "${extra[@]}" > "$work/$mode.1.out" 2>&1 &
  pid=$!
  wait_mid_part "$d" $pid || { cat "$work/$mode.1.out"; fail "$mode: part 2 never began"; }
  [ $mode = lmp-in-checkpoint ] || wait_deeper "$d" $pid || { cat "$work/$mode.1.out"; fail "$mode: part 2 stopped early"; }
  case $mode in
    lmp-mid-part)
      kill -KILL "$(lmp_of "$d")" ;;
    lmp-in-checkpoint)
      mkfifo "$d/chain/test-ckpt.fifo" "$d/chain/test-ckpt.hold"
      exec 8<> "$d/chain/test-ckpt.fifo"  # read-write: the open does not block, the read waits for the hook
      read -r -t 900 -u 8 ckpt || fail "$mode: no checkpoint reached the hook"
      exec 8<&-
      rm -f "$d/chain/test-ckpt.fifo"  # the resumed legs pass the hook by
      # the hook now waits on test-ckpt.hold: the checkpoint is half-written, and stays so
      [ -s "$d/$ckpt.restart.bin" ] && [ ! -e "$d/$ckpt.state.lmp" ] ||
        { ls -l "$d/chain"; fail "$mode: $ckpt is not half-written"; }
      kill -KILL "$(lmp_of "$d")"
      exec 8> "$d/chain/test-ckpt.hold" && exec 8>&-  # lets the hook's orphaned cat end
      rm -f "$d/chain/test-ckpt.hold"
      echo "chain-crash: $mode: lmp killed in the write of $ckpt (restart written, no state file)" ;;
    wrapper-and-lmp)
      kill -KILL -- -$pid ;;
  esac
  rc=0; wait $pid 2> /dev/null || rc=$?
  [ $rc -ne 0 ] || fail "$mode: the killed leg exited 0"
  # every process of the killed leg holds its lock (fd 9: lmp, and the checkpoint hook's shell and cat,
  # which end only now that the hold FIFO is open); a SIGKILLed process lets go of it only when it has
  # exited, which on a loaded machine may come after the resume below starts: wait for them all
  flock -w 120 "$d/chain/lock" true || fail "$mode: the killed leg's processes still hold chain/lock after 120 s"
  # the newest checkpoint complete at the kill (its state file is written last): stage and part, where the
  # resumed leg must start
  newest=$(ls "$d"/chain/ckpt_*.state.lmp 2> /dev/null | sort | tail -n 1)
  at_kill=$(awk '$2 == "chain_stage" {s = $4} $2 == "chain_part" {p = $4} END {print s " " p}' "$newest")
  # how far the killed leg got: its log (LAMMPS writes it in blocks) and the frames it dumped
  dumped=$(last_dumped "$d/parts/dump.part-0002.txt.zst")
  # resumed until done (each call a leg; 75 means call again)
  for leg in 2 3 4 5; do
    rc=0; "$inputs/run-flow.sh" $flow ci "$d" > "$work/$mode.$leg.out" 2>&1 || rc=$?
    [ $rc -eq 0 ] && break
    [ $rc -eq 75 ] || { cat "$work/$mode.$leg.out"; fail "$mode: leg $leg exited $rc"; }
  done
  [ $rc -eq 0 ] || fail "$mode: not done after 5 legs"
  h5values() { h5dump -y -w 0 -A 0 -d "$2" "$1" | sed -n '/DATA {/,/}/p' | sed '1d;$d' | tr ',' ' '; }
  got=$(for f in "$d"/parts/part-*.bins.h5; do h5values "$f" /frames/timestep; done | tr -s ' \n' ' ' | sed 's/^ //; s/ $//')
  [ "$got" = "$(seq -s ' ' 0 2000 60000)" ] || fail "$mode: frames '$got'"
  "$build/ngf-average" -q --min-strain 1 "$d"/parts/part-*.bins.h5 -o "$work/$mode.profile.tsv"
  cmp <(grep -v '^#' "$work/a.profile.tsv") <(grep -v '^#' "$work/$mode.profile.tsv") ||
    fail "$mode: profile differs from the uninterrupted one"
  read -r _ _ killed_last < <(leg_steps "$d/log.lammps" | sed -n 1p)
  [ "$dumped" -gt "$killed_last" ] && killed_last=$dumped
  read -r _ resumed_first _ < <(leg_steps "$d/log.lammps" | sed -n 2p)
  # the kill came after the step last logged or dumped and, mid-part, before the next frame (dumped
  # every 2000 steps at this scale; the dump grew within 10 ms of each frame); in a checkpoint's write
  # it came at the checkpoint's step, which the killed leg logged last
  upper=$killed_last
  [ $mode = lmp-in-checkpoint ] || upper=$((killed_last + 2000))
  redone=$((killed_last - resumed_first)) redone_max=$((upper - resumed_first))
  # the second leg started at the newest checkpoint complete at the kill (the ledger's start stage and part)
  resumed_at=$(awk -F'\t' '$1 == "leg-002" {print $5 " " $6}' "$d/ledger.tsv")
  [ "$resumed_at" = "$at_kill" ] || fail "$mode: resumed at stage/part $resumed_at, not at the newest complete checkpoint's $at_kill"
  # at most restart_every steps redone; one frame interval more where a loaded machine let the leg run on
  # into the next checkpoint's write before the kill (that checkpoint had no state file yet: resumed from
  # the one before, as the line above checks)
  slack=0
  [ $mode = lmp-mid-part ] && [ "$killed_last" -ge $((resumed_first + restart_every)) ] && slack=2000
  [ "$redone" -ge 0 ] && [ "$redone_max" -le $((restart_every + slack)) ] ||
    fail "$mode: killed between steps $killed_last and $upper, resumed at $resumed_first: up to $redone_max steps redone, more than restart_every $restart_every"
  echo "chain-crash: $mode: every frame once, the uninterrupted profile; killed between steps $killed_last and $upper" \
    "(logged or dumped), resumed at $resumed_first: $redone to $redone_max steps redone (restart_every $restart_every)"
done
echo "chain-crash: pass"
