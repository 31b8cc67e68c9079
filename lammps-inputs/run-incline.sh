#!/usr/bin/env bash
# Runs a steady incline flow (in.incline) as a chain that survives any stop, as run-flow.sh runs the 20
# flows:
#   run-incline.sh THETA N OUTDIR [extra lmp arguments, e.g. -var box_x_d 20 -var box_y_d 20]
# N grains (the base's among them) at THETA degrees. A first call fixes the plan in OUTDIR/chain/plan from
# the environment (the defaults in brackets), copies the deck into OUTDIR/deck and keeps the extra
# arguments; a later call resumes from the newest intact checkpoint with the same plan, deck and
# arguments (other values in the environment are ignored, and said so; other arguments are refused; a
# done chain called with a longer GOAL_TAU samples on to it):
#   KAPPA [5e4]          the stiffness kn/(P0 d)
#   APPROACH_TAU [600]   the approach to steady flow, in tau = sqrt(d/G), not sampled
#   PART_TAU [50]        one leg: a segment of the approach, or one sampled part
#   GOAL_TAU [150]       the sampled window (its goal: sampling stops when it is reached)
#   PART_FRAMES [50]     dump frames per sampled part
# Each leg is one lmp process that runs one segment and ends with a checkpoint (in.incline: -var resume,
# -var ckpt_out; the contact stress across each checkpoint is checked to be the writer's). A sampled part
# becomes layer data at once (OUTDIR/parts/part-K.bins.h5, with NGF_BIN=path/to/ngf-bin, required) and its
# dump is removed. A call runs legs until the chain is done or stopped; each leg's CPU time is a line of
# OUTDIR/ledger.tsv (run-flow.sh's format: stage 4 the approach, 5 sampling, 6 done).
# Exit 0 when done (OUTDIR/.done: the parts are the window), 75 when stopped (SIGTERM, SIGINT, SIGHUP:
# call again to resume), 3 when the layer stopped or did not flow (not a steady flow: the log says which),
# 2 for a usage error, 1 for a failure.
set -euo pipefail
main() {
  theta=${1:-} n=${2:-} out=${3:-}
  usage="run-incline.sh THETA N OUTDIR [lmp arguments]"
  [[ $theta =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "run-incline.sh: THETA must be an angle in degrees, not '$theta' ($usage)" >&2; exit 2; }
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "run-incline.sh: N must be a number of grains, not '$n' ($usage)" >&2; exit 2; }
  [ -n "$out" ] || { echo "run-incline.sh: no OUTDIR ($usage)" >&2; exit 2; }
  shift 3
  here=$(cd "$(dirname "$0")" && pwd)
  # shellcheck source=chain-lib.sh
  . "$here/chain-lib.sh"
  flow=incline-$theta-$n
  die() { echo "run-incline.sh: $flow: $1" >&2; exit "${2:-2}"; }
  [ -n "${NGF_BIN:-}" ] && [ -x "$NGF_BIN" ] || die "NGF_BIN must name ngf-bin (each sampled part becomes layer data at once)"
  stop_asked=0 child=
  stop() { stop_asked=1; [ -z "$child" ] || kill -TERM "$child" 2> /dev/null || true; }
  trap stop TERM INT HUP
  mkdir -p "$out/chain" "$out/parts"
  out=$(cd "$out" && pwd)
  # one driver at a time in a run directory (chain-lib.sh: lmp inherits the lock)
  chain_lock "$out" || die "another run-incline.sh is running in $out (chain/lock)"
  plan() { awk -v k="$1" '$1 == k {print $2}' "$out/chain/plan"; }
  # a done chain called with a longer GOAL_TAU is extended: its sampling goes on to the new goal (the plan
  # records the change); otherwise a done chain stays done
  if [ -f "$out/.done" ]; then
    if [ -n "${GOAL_TAU:-}" ] && awk -v a="$GOAL_TAU" -v b="$(plan goal_tau)" 'BEGIN {exit !(a > b)}'; then
      printf '# %s: goal_tau %s -> %s (extended)\n' "$(date -u +%FT%TZ)" "$(plan goal_tau)" "$GOAL_TAU" >> "$out/chain/plan"
      awk -v g="$GOAL_TAU" '$1 == "goal_tau" {$2 = g} {print}' "$out/chain/plan" > "$out/chain/plan.new" && mv "$out/chain/plan.new" "$out/chain/plan"
      rm -f "$out/.done"
      echo "run-incline.sh: $flow: extended to $GOAL_TAU tau sampled" >&2
    else
      echo "run-incline.sh: $flow: done ($out/.done)"; exit 0
    fi
  fi

  damaged=$(chain_set_aside_damaged "$out")
  resume=$(chain_latest_checkpoint "$out")
  if [ "$resume" = none ]; then
    [ -z "$(ls -A "$out/parts" 2> /dev/null)" ] ||
      die "$out has sampled parts but no checkpoint to resume from: remove the directory to start over"
    mkdir -p "$out/deck"
    cp "$here/in.incline" "$here/material.lmp" "$here/part-done.sh" "$out/deck/"
    printf 'theta %s\nn_grains %s\nkappa %s\napproach_tau %s\npart_tau %s\ngoal_tau %s\npart_frames %s\n' \
      "$theta" "$n" "${KAPPA:-5e4}" "${APPROACH_TAU:-600}" "${PART_TAU:-50}" "${GOAL_TAU:-150}" "${PART_FRAMES:-50}" > "$out/chain/plan"
    : > "$out/chain/args"
    [ $# -eq 0 ] || printf '%s\n' "$@" > "$out/chain/args"
  else
    [ "$(chain_state_value "$out/chain/$resume.state.lmp" chain_flow)" = "$flow" ] ||
      die "$out/chain/$resume is a checkpoint of $(chain_state_value "$out/chain/$resume.state.lmp" chain_flow), not of $flow"
    if [ $# -gt 0 ] && [ "$(printf '%s\n' "$@")" != "$(cat "$out/chain/args")" ]; then
      die "a resumed chain keeps the arguments it started with ($(tr '\n' ' ' < "$out/chain/args")), not: $*"
    fi
  fi
  for k in KAPPA APPROACH_TAU PART_TAU GOAL_TAU PART_FRAMES; do
    v=${!k:-} p=$(plan "$(tr 'A-Z' 'a-z' <<<"$k")")
    [ -z "$v" ] || [ "$v" = "$p" ] || echo "run-incline.sh: $flow: $k=$v ignored: the chain keeps its plan ($k $p, chain/plan)" >&2
  done
  mapfile -t extra < "$out/chain/args"
  kappa=$(plan kappa)
  steps_per_tau=$("$(dirname "$NGF_BIN")/ngf-study" steps --kappa "$kappa" --per-tau) || die "no ngf-study beside $NGF_BIN"
  tau_steps() { awk -v t="$1" -v s="$steps_per_tau" 'BEGIN {printf "%d", t * s + 0.5}'; }
  approach_steps=$(tau_steps "$(plan approach_tau)") part_steps=$(tau_steps "$(plan part_tau)")
  part_frames=$(plan part_frames)
  part_steps=$(( part_steps / part_frames * part_frames ))  # whole frames: dump every part_steps/part_frames
  n_parts=$(awk -v g="$(plan goal_tau)" -v p="$(plan part_tau)" 'BEGIN {n = g / p; printf "%d", (n == int(n) ? n : int(n) + 1)}')
  # this chain's own copy of ngf-bin, which part-done.sh (in.flow's part hook) runs on each part
  chain_copy_tools "$out" "$NGF_BIN" || die "the leg's ngf-bin is not there"
  rm -f "$out/chain/hook_failed"
  # (a chain begun before part-done.sh was in the deck copy)
  [ -x "$out/deck/part-done.sh" ] || cp "$here/part-done.sh" "$out/deck/"
  chain_ledger_header "$out"
  [ -z "$damaged" ] || {
    printf '# checkpoint %s damaged (restart missing, cut short or not its checksum): set aside as chain/*.damaged\n' "$damaged" >> "$out/ledger.tsv"
    echo "run-incline.sh: $flow: checkpoint $damaged damaged: set aside, resuming from $resume" >&2; }
  cd "$out"
  log() { zstd -dcq "log.$legname.lammps.zst" 2> /dev/null || cat "log.$legname.lammps"; }  # the current leg's log

  while :; do
    [ "$stop_asked" -eq 0 ] || { echo "run-incline.sh: $flow: stopped; run again to resume" >&2; exit 75; }
    resume=$(chain_latest_checkpoint .)
    if [ "$resume" = none ]; then done_steps=0 done_part=0
    else
      done_steps=$(chain_state_value "chain/$resume.state.lmp" chain_approach_steps)
      done_part=$(chain_state_value "chain/$resume.state.lmp" chain_part)
    fi
    # the sampled parts done so far must all have their layer data (chain-lib.sh)
    why=$(chain_convert_parts "$done_part") || die "$why" 1
    if [ "$done_part" -ge "$n_parts" ]; then
      touch .done
      echo "run-incline.sh: $flow: done: $n_parts parts of $(plan part_tau) tau sampled after $(plan approach_tau) tau of approach"
      exit 0
    fi
    serial=$([ "$resume" = none ] && echo 0 || echo $((10#${resume#ckpt_})))
    ckpt=$(printf 'chain/ckpt_%06d' $((serial + 1)))
    if [ "$done_steps" -lt "$approach_steps" ]; then
      seg=$(( approach_steps - done_steps < part_steps ? approach_steps - done_steps : part_steps ))
      stage0=4 vars=(-var steps_flow "$seg" -var steps_sample 0 -var part 0)
    else
      stage0=5 vars=(-var steps_flow 0 -var steps_sample "$part_steps" -var frames "$part_frames" -var part $((done_part + 1)))
    fi
    [ "$resume" = none ] || vars+=(-var resume "chain/$resume")
    leg=$(chain_next_leg .) && legname=$(printf 'leg-%03d' "$leg")
    started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
    chain_run_leg "$legname" lmp -in deck/in.incline -log "log.$legname.lammps" -screen none -var deckdir deck -var outdir . \
      -var flow "$flow" -var theta "$theta" -var n_grains "$n" -var kappa "$kappa" -var approach_done "$done_steps" \
      -var ckpt_out "$ckpt" "${vars[@]}" "${extra[@]}"
    rc=$leg_rc
    cur=$(chain_latest_checkpoint .)
    end_part=$([ "$cur" = none ] && echo 0 || chain_state_value "chain/$cur.state.lmp" chain_part)
    end_stage=$([ "$cur" = none ] && echo 0 || { [ "$end_part" -gt 0 ] && echo 5 || echo 4; })
    [ "$end_part" -lt "$n_parts" ] || end_stage=6
    printf '%s\t%s\t%s\t1\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$legname" "$started" "$(hostname)" "$stage0" "$done_part" \
      "$end_stage" "$end_part" "$leg_wall" "$leg_cpu" "$rc" >> ledger.tsv
    # an approach leg's log is long (a run of check_every steps at a time, each with its statistics): packed
    zstd -q -19 --rm -f "log.$legname.lammps" -o "log.$legname.lammps.zst" 2> /dev/null || true
    [ "$stop_asked" -eq 0 ] || { echo "run-incline.sh: $flow: $legname stopped (exit $rc); run again to resume" >&2; exit 75; }
    why=$(chain_check_segment_leg "$legname" "$rc" "$ckpt" "$serial") || die "$why" 1
    if log | grep -qE '^(STOPPED|UNDECIDED)'; then
      die "not a steady flow: $(log | grep -m1 -E '^(STOPPED|UNDECIDED)')" 3
    fi
  done
}

# on one line: bash reads a script as it runs, and the file may change before main returns
main "$@"; exit $?
