#!/usr/bin/env bash
# Runs an annular shear flow (in.annulus) as a chain that survives any stop, as run-incline.sh runs the incline:
#   run-annulus.sh VI_V0 OUTDIR [extra lmp arguments, e.g. -var Ri_d 8 -var Ro_d 20]
# The inner cylinder's face turns at VI_V0 * V0. A first call fixes the plan in OUTDIR/chain/plan from the
# environment (the defaults in brackets), copies the deck into OUTDIR/deck and keeps the extra arguments; a
# later call resumes from the newest intact checkpoint with the same plan, deck and arguments (other values
# in the environment are ignored, and said so; other arguments are refused):
#   KAPPA [3e4]              the stiffness kn/(P0 d)
#   STEPS_PACK [60000]       the packing's steps (frictionless, toward the core)
#   STEPS_PRESS [40000]      the press's (the outer cylinder brought to its load)
#   APPROACH_TRAVEL_D [20]   the shear before sampling: the inner face's travel in grain diameters
#   PART_TRAVEL_D [10]       one leg: a segment of the approach, or one sampled part (its travel)
#   GOAL_TRAVEL_D [40]       the sampled window (its goal: sampling stops when the face has travelled it)
#   PART_FRAMES [25]         dump frames per sampled part
# A travel is the same strain at the inner wall for every speed: a slow cylinder's run is as much longer as
# its speed is lower (ngf-study steps --plan: study/travel_plan.hpp). Each leg is one lmp process that
# runs one segment and ends with a checkpoint (the torques across it checked by in.annulus). A sampled part
# becomes layer data at once (OUTDIR/parts/part-K.bins.h5, with NGF_BIN=path/to/ngf-bin, required; the
# axis from the run's metadata) and its dump is removed; its torques stay (parts/torque.part-K.txt). Each
# leg's CPU time is a line of OUTDIR/ledger.tsv (run-flow.sh's format: stage 1 the packing and press, 4 the
# approach, 5 sampling, 6 done).
# Exit 0 when done (OUTDIR/.done), 75 when stopped (SIGTERM, SIGINT, SIGHUP: call again to resume), 2 for a
# usage error, 1 for a failure. The flow's name (its metadata's, meta.NAME.txt) is OUTDIR's last component.
set -euo pipefail
main() {
  vi=${1:-} out=${2:-}
  usage="run-annulus.sh VI_V0 OUTDIR [lmp arguments]"
  [[ $vi =~ ^[0-9]*[.]?[0-9]+([eE]-?[0-9]+)?$ ]] && awk -v v="$vi" 'BEGIN {exit !(v > 0)}' ||
    { echo "run-annulus.sh: VI_V0 must be a positive speed in V0, not '$vi' ($usage)" >&2; exit 2; }
  [ -n "$out" ] || { echo "run-annulus.sh: no OUTDIR ($usage)" >&2; exit 2; }
  shift 2
  here=$(cd "$(dirname "$0")" && pwd)
  # shellcheck source=chain-lib.sh
  . "$here/chain-lib.sh"
  die() { echo "run-annulus.sh: $out: $1" >&2; exit "${2:-2}"; }
  [ -n "${NGF_BIN:-}" ] && [ -x "$NGF_BIN" ] || die "NGF_BIN must name ngf-bin (each sampled part becomes layer data at once)"
  stop_asked=0 child=
  stop() { stop_asked=1; [ -z "$child" ] || kill -TERM "$child" 2> /dev/null || true; }
  trap stop TERM INT HUP
  mkdir -p "$out/chain" "$out/parts"
  out=$(cd "$out" && pwd)
  # the flow's name, in its metadata and every file made from it: the run directory's
  flow=$(basename "$out")
  chain_lock "$out" || die "another run-annulus.sh is running in $out (chain/lock)"
  plan() { awk -v k="$1" '$1 == k {print $2}' "$out/chain/plan"; }
  [ ! -f "$out/.done" ] || { echo "run-annulus.sh: $out: done ($out/.done)"; exit 0; }

  damaged=$(chain_set_aside_damaged "$out")
  resume=$(chain_latest_checkpoint "$out")
  keys="KAPPA STEPS_PACK STEPS_PRESS APPROACH_TRAVEL_D PART_TRAVEL_D GOAL_TRAVEL_D PART_FRAMES"
  if [ "$resume" = none ]; then
    [ -z "$(ls -A "$out/parts" 2> /dev/null)" ] ||
      die "$out has sampled parts but no checkpoint to resume from: remove the directory to start over"
    mkdir -p "$out/deck"
    cp "$here/in.annulus" "$here/material.lmp" "$here/part-done.sh" "$out/deck/"
    printf 'vi_v0 %s\nkappa %s\nsteps_pack %s\nsteps_press %s\napproach_travel_d %s\npart_travel_d %s\ngoal_travel_d %s\npart_frames %s\n' \
      "$vi" "${KAPPA:-3e4}" "${STEPS_PACK:-60000}" "${STEPS_PRESS:-40000}" "${APPROACH_TRAVEL_D:-20}" "${PART_TRAVEL_D:-10}" \
      "${GOAL_TRAVEL_D:-40}" "${PART_FRAMES:-25}" > "$out/chain/plan"
    : > "$out/chain/args"
    [ $# -eq 0 ] || printf '%s\n' "$@" > "$out/chain/args"
  else
    [ "$(plan vi_v0)" = "$vi" ] || die "the chain in $out turns its inner cylinder at $(plan vi_v0) V0, not $vi"
    if [ $# -gt 0 ] && [ "$(printf '%s\n' "$@")" != "$(cat "$out/chain/args")" ]; then
      die "a resumed chain keeps the arguments it started with ($(tr '\n' ' ' < "$out/chain/args")), not: $*"
    fi
  fi
  for k in $keys; do
    v=${!k:-} p=$(plan "$(tr 'A-Z' 'a-z' <<<"$k")")
    [ -z "$v" ] || [ "$v" = "$p" ] || echo "run-annulus.sh: $out: $k=$v ignored: the chain keeps its plan ($k $p, chain/plan)" >&2
  done
  mapfile -t extra < "$out/chain/args"
  kappa=$(plan kappa)
  # the legs' steps and the window's parts from the plan's travels (study/travel_plan.hpp)
  study=$(dirname "$NGF_BIN")/ngf-study
  plan_text=$("$study" steps --kappa "$kappa" --speed "$vi" --plan "$(plan approach_travel_d),$(plan part_travel_d),$(plan goal_travel_d)" \
              --frames "$(plan part_frames)") || die "no travel plan from $study"
  planned() { awk -v k="$1" '$1 == k {print $2}' <<<"$plan_text"; }
  approach_steps=$(planned approach_steps) segment_steps=$(planned segment_steps) part_steps=$(planned part_steps)
  part_frames=$(planned frames_per_part) n_parts=$(planned n_parts) frames_total=$(planned frames_total)
  chain_copy_tools "$out" "$NGF_BIN" || die "the leg's ngf-bin is not there"
  rm -f "$out/chain/hook_failed"
  chain_ledger_header "$out"
  [ -z "$damaged" ] || {
    printf '# checkpoint %s damaged (restart missing, cut short or not its checksum): set aside as chain/*.damaged\n' "$damaged" >> "$out/ledger.tsv"
    echo "run-annulus.sh: $out: checkpoint $damaged damaged: set aside, resuming from $resume" >&2; }
  cd "$out"

  while :; do
    [ "$stop_asked" -eq 0 ] || { echo "run-annulus.sh: $out: stopped; run again to resume" >&2; exit 75; }
    resume=$(chain_latest_checkpoint .)
    if [ "$resume" = none ]; then done_steps=-1 done_part=0
    else
      done_steps=$(chain_state_value "chain/$resume.state.lmp" chain_approach_steps)
      done_part=$(chain_state_value "chain/$resume.state.lmp" chain_part)
    fi
    # the sampled parts done so far must all have their layer data (chain-lib.sh)
    why=$(chain_convert_parts "$done_part") || die "$why" 1
    if [ "$done_part" -ge "$n_parts" ]; then
      touch .done
      echo "run-annulus.sh: $out: done: $n_parts parts of $(plan part_travel_d) d sampled after $(plan approach_travel_d) d of approach"
      exit 0
    fi
    serial=$([ "$resume" = none ] && echo 0 || echo $((10#${resume#ckpt_})))
    ckpt=$(printf 'chain/ckpt_%06d' $((serial + 1)))
    if [ "$done_steps" -lt 0 ]; then
      stage0=1 vars=(-var steps_flow 0 -var steps_sample 0 -var part 0) done_steps=0
    elif [ "$done_steps" -lt "$approach_steps" ]; then
      seg=$(( approach_steps - done_steps < segment_steps ? approach_steps - done_steps : segment_steps ))
      stage0=4 vars=(-var steps_flow "$seg" -var steps_sample 0 -var part 0)
    else
      stage0=5 vars=(-var steps_flow 0 -var steps_sample "$part_steps" -var frames "$part_frames" -var part $((done_part + 1))
                     -var frames_total "$frames_total")
    fi
    [ "$resume" = none ] || vars+=(-var resume "chain/$resume")
    leg=$(chain_next_leg .) && legname=$(printf 'leg-%03d' "$leg")
    started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
    chain_run_leg "$legname" lmp -in deck/in.annulus -log "log.$legname.lammps" -screen none -var deckdir deck -var outdir . \
      -var flow "$flow" -var Vi_V0 "$vi" -var kappa "$kappa" -var steps_pack "$(plan steps_pack)" -var steps_press "$(plan steps_press)" \
      -var approach_done "$done_steps" -var ckpt_out "$ckpt" "${vars[@]}" "${extra[@]}"
    rc=$leg_rc
    cur=$(chain_latest_checkpoint .)
    end_part=$([ "$cur" = none ] && echo 0 || chain_state_value "chain/$cur.state.lmp" chain_part)
    # the ledger's stages as in.flow's (1 packing, 4 the approach, 5 sampling, 6 done): a checkpoint after the press
    # stands at the approach
    end_stage=$([ "$cur" = none ] && echo 0 || { [ "$end_part" -gt 0 ] && echo 5 || echo 4; })
    [ "$end_part" -lt "$n_parts" ] || end_stage=6
    printf '%s\t%s\t%s\t1\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$legname" "$started" "$(hostname)" "$stage0" "$done_part" \
      "$end_stage" "$end_part" "$leg_wall" "$leg_cpu" "$rc" >> ledger.tsv
    zstd -q -19 --rm -f "log.$legname.lammps" -o "log.$legname.lammps.zst" 2> /dev/null || true
    [ "$stop_asked" -eq 0 ] || { echo "run-annulus.sh: $out: $legname stopped (exit $rc); run again to resume" >&2; exit 75; }
    why=$(chain_check_segment_leg "$legname" "$rc" "$ckpt" "$serial") || die "$why" 1
    # (a sampled part becomes layer data at the top of the loop)
  done
}

# on one line: bash reads a script as it runs, and the file may change before main returns
main "$@"; exit $?
