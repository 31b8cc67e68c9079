#!/usr/bin/env bash
# Runs one flow of flows.tsv as a chain that survives any stop:
#   run-flow.sh FLOW SCALE OUTDIR [NP [extra lmp arguments, e.g. -var bench_stress 1]]
# A first call starts the run in OUTDIR (a copy of the deck in OUTDIR/deck, the extra arguments kept in
# OUTDIR/chain/args); a later call on the same OUTDIR resumes from its latest checkpoint (in.flow: a
# restart file and the chain state, every restart_every steps and at every stage change) with the same
# deck copy and arguments, whatever was killed before (SIGTERM, Ctrl-C, a batch job's wall time, the
# machine). Each call is a leg: its log is OUTDIR/log.leg-NNN.lammps, its CPU time a line of
# OUTDIR/ledger.tsv. Exit 0 when the chain is done, 75 when the leg was stopped before (resume later).
# Sampled parts: with NGF_BIN=path/to/ngf-bin in the environment each finished part is turned into
# layer data (OUTDIR/parts/part-NNNN.bins.h5, compressed) and its dump removed, and the scale's goal
# (in.flow: goal_window_dv0, part-goal.sh) may end sampling early; without NGF_BIN the part dumps are
# joined into OUTDIR/dump.FLOW.txt.zst at the end, as one run would have written it. Per-flow knobs of
# a scale: the flow's row of scale-SCALE.flows.tsv (flow, then -var NAME VALUE pairs); the extra
# arguments override them (LAMMPS keeps the first -var of a name, and they come first).
# When the chain is done, OUTDIR/log.lammps holds every leg's log (the legs' own logs are removed) and
# the MEAN_TOP_WALL_PRESSURE line, and the deck copy is packed into OUTDIR/deck.tar.zst.
set -euo pipefail
# the whole script is one function, read before it runs: bash reads a script as it goes, and a leg
# lasts hours, during which this file may be edited
main() {
  flow=$1 scale=$2 out=$3 np=${4:-1}
  shift $(( $# < 4 ? $# : 4 ))
  [[ $np =~ ^[1-9][0-9]*$ ]] || { echo "run-flow.sh: NP must be a positive integer, not '$np' (run-flow.sh FLOW SCALE OUTDIR [NP [lmp arguments]])" >&2; exit 2; }
  here=$(cd "$(dirname "$0")" && pwd)
  # shellcheck source=chain-lib.sh
  . "$here/chain-lib.sh"
  # a stop asked for (SIGTERM: a batch job's wall time is near) outside LAMMPS's run is remembered, not
  # obeyed at once: before LAMMPS starts the leg then ends without starting it, and after LAMMPS the
  # short bookkeeping (ledger line, continuity check, the finished chain's packing) is done first, so
  # a stop arriving just as the chain finishes still ends the leg with 0 (done) or 75 (to resume)
  stop_asked=0
  trap 'stop_asked=1' TERM INT HUP
  die() { echo "run-flow.sh: $flow: $*" >&2; exit 2; }
  row=$(awk -F'\t' -v f="$flow" '!/^#/ && $1 == f' "$here/flows.tsv")
  [ -n "$row" ] || { echo "run-flow.sh: no flow '$flow' in flows.tsv" >&2; exit 2; }
  IFS=$'\t' read -r name family vf pf gf theta topbc <<<"$row"
  mkdir -p "$out/chain" "$out/parts"
  out=$(cd "$out" && pwd)
  # one leg at a time in a run directory (two would write the same checkpoints and parts); lmp inherits
  # the lock, so it is held until the leg's LAMMPS has ended, and so do LAMMPS's hooks: a part's
  # conversion orphaned by a killed lmp still holds it until it has written its layer data
  chain_lock "$out" || die "another leg, or a killed leg's part conversion, is running in $out (chain/lock)"

  # the checkpoint to go on from: the newest whose state file (written after its restart) exists and
  # whose restart matches the checksum in it (checkpoints from before the checksums: the restart exists);
  # a damaged newest checkpoint (its restart missing, cut short or changed): set aside, said in the log
  # and the ledger, and the chain goes on from the one before (at most one more restart interval lost)
  damaged=$(chain_set_aside_damaged "$out")
  # a finished chain needs no checkpoint (its restart files may be gone): nothing to do
  if grep -q '^CHAIN_DONE' "$out/log.lammps" 2> /dev/null && grep -q '^MEAN_TOP_WALL_PRESSURE' "$out/log.lammps"; then exit 0; fi
  resume=$(chain_latest_checkpoint "$out")
  # data without a checkpoint to go on from: never start over on top of them
  if [ "$resume" = none ] && [ -n "$(ls -A "$out/parts" 2> /dev/null)" ]; then
    die "$out has sampled parts but no checkpoint to resume from: remove the directory to start over"
  fi
  state_value() { chain_state_value "$out/chain/$resume.state.lmp" "$1"; }
  if [ "$resume" = none ]; then
    # nothing to go on from (new, or stopped before the first checkpoint): start from the beginning
    # the run reads its own copy of the deck: LAMMPS reads input files as it goes, so editing the decks
    # during a run would change it midway; the copy also records what made the data
    mkdir -p "$out/deck"
    cp "$here/in.flow" "$here/chain-setup.lmp" "$here/material.lmp" "$here/fixed-volume.lmp" "$here/metadata.lmp" "$here/scale-$scale.lmp" \
       "$here/part-done.sh" "$here/part-goal.sh" "$out/deck/"
    [ ! -f "$here/scale-$scale.flows.tsv" ] || cp "$here/scale-$scale.flows.tsv" "$out/deck/"
    : > "$out/chain/args"
    [ $# -eq 0 ] || printf '%s\n' "$@" > "$out/chain/args"
  else
    [ "$(state_value chain_flow)" = "$name" ] && [ "$(state_value chain_scale)" = "$scale" ] ||
      die "$out/chain/$resume is a checkpoint of $(state_value chain_flow) at scale $(state_value chain_scale), not of $name at $scale"
    if [ $# -gt 0 ] && [ "$(printf '%s\n' "$@")" != "$(cat "$out/chain/args")" ]; then
      die "a resumed chain keeps the arguments it started with ($(tr '\n' ' ' < "$out/chain/args")), not: $*"
    fi
  fi
  mapfile -t extra < "$out/chain/args"
  if [ -f "$out/deck/scale-$scale.flows.tsv" ]; then
    read -r -a per_flow <<<"$(awk -F'\t' -v f="$name" '!/^#/ && $1 == f {$1 = ""; print}' "$out/deck/scale-$scale.flows.tsv")"
    # the caller's arguments first: LAMMPS keeps an index variable's first definition, so they win
    extra=("${extra[@]}" "${per_flow[@]}")
  fi

  if [[ $pf == from:* ]]; then
    src=${pf#from:}
    log="$(dirname "$out")/$src/log.lammps"
    [ -f "$log" ] || die "needs $src first (no $log)"
    # mean top-wall pressure over the sampled stage of the source run
    p=$(awk '/^MEAN_TOP_WALL_PRESSURE/ {print $2}' "$log" | tail -1)
    [ -n "$p" ] || die "no MEAN_TOP_WALL_PRESSURE in $log"
    extra+=(-var Pwall_abs "$p")
    pf=1
  fi
  hook=()
  if [ -n "${NGF_BIN:-}" ]; then
    hook=(-var part_hook "deck/part-done.sh" -var part_hook_on 1)
    # (ngf-average and ngf-study too: the goal check after each part runs them)
    chain_copy_tools "$out" "$NGF_BIN" "$(dirname "$NGF_BIN")/ngf-average" "$(dirname "$NGF_BIN")/ngf-study" || die "the leg's tools are not there"
    if [ -n "${NGF_KEEP_DUMPS:-}" ]; then touch "$out/chain/keep-dumps"; else rm -f "$out/chain/keep-dumps"; fi
  fi

  lmp_cmd=(lmp)
  # NGF_MPIRUN replaces the MPI launcher (e.g. "srun" inside a Slurm job)
  if [ "$np" -gt 1 ]; then
    if [ -n "${NGF_MPIRUN:-}" ]; then read -r -a lmp_cmd <<<"$NGF_MPIRUN"; lmp_cmd+=(lmp); else lmp_cmd=(mpirun --allow-run-as-root -np "$np" lmp); fi
  fi
  # the next leg's number: after the legs logged so far (a leg killed before its ledger line still
  # left a log) and those in the ledger
  leg=$(chain_next_leg "$out")
  legname=$(printf 'leg-%03d' "$leg")
  chain_ledger_header "$out"
  if [ -n "$damaged" ]; then
    note="checkpoint $damaged damaged (restart missing, cut short or not its checksum): set aside as chain/*.damaged; $legname resumes from $resume"
    printf '# %s\n' "$note" >> "$out/ledger.tsv"
    echo "run-flow.sh: $flow: $note" >&2
  fi
  stage0=$([ "$resume" = none ] && echo 1 || state_value chain_stage)
  part0=$([ "$resume" = none ] && echo 0 || state_value chain_part)
  started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
  cd "$out"
  # lmp runs in the background so that a SIGTERM or SIGINT reaching this script (a batch job's wall
  # time, Ctrl-C) is passed on to it at once; whatever stops it, the leg's ledger line is written. CPU
  # time: this shell's children (lmp, the part hooks it ran, mpirun's ranks), from the builtin times.
  child=
  stop() { stop_asked=1; [ -z "$child" ] || kill -TERM "$child" 2>/dev/null || true; }
  trap stop TERM INT HUP
  [ "$stop_asked" -eq 0 ] || { echo "run-flow.sh: $flow: stopped before LAMMPS started; run again to resume" >&2; exit 75; }
  chain_run_leg "$legname" "${lmp_cmd[@]}" -in deck/in.flow -log "log.$legname.lammps" -screen none -var deckdir deck -var outdir . \
    -var flow "$name" -var family "$family" -var Vf "$vf" -var Pf "$pf" -var Gf "$gf" -var theta "$theta" \
    -var topbc "$topbc" -var scale "$scale" -var resume "$resume" "${hook[@]}" "${extra[@]}"
  rc=$leg_rc wall=$leg_wall cpu=$leg_cpu
  trap 'stop_asked=1' TERM INT HUP
  cur=$(chain_latest_checkpoint .)
  end_stage=$([ "$cur" = none ] && echo 0 || chain_state_value "chain/$cur.state.lmp" chain_stage)
  end_part=$([ "$cur" = none ] && echo 0 || chain_state_value "chain/$cur.state.lmp" chain_part)
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$legname" "$started" "$(hostname)" "$np" "$stage0" "$part0" \
    "$end_stage" "$end_part" "$wall" "$cpu" "$rc" >> ledger.tsv
  if grep -q "different newton" "log.$legname.lammps" 2>/dev/null; then
    echo "run-flow.sh: $flow: LAMMPS read a restart written with another newton setting (log.$legname.lammps)" >&2; exit 1
  fi
  # continuity across every checkpoint a process resumed from: the contact stress sums (xz, zz), the top
  # wall's height and pressure computed from the restored state must be the writer's (in.flow prints both
  # sides; exact here, as LAMMPS restores positions, velocities and contact history bit for bit)
  if [ -s parts/continuity.txt ] && ! awk '
    $3 == "closed" {c[$1 " " $2] = $0}
    $3 == "resumed" && (($1 " " $2) in c) {
      split(c[$1 " " $2], w, " ")
      scale = (w[5] < 0 ? -w[5] : w[5])
      for (i = 4; i <= 7; i++) {
        d = $i - w[i]; if (d < 0) d = -d
        ref = (i <= 5 ? scale : (w[i] < 0 ? -w[i] : w[i]))
        if (d > 1e-9 * ref) {printf "part %d, step %d: %s %s after the restart, %s before\n", $1, $2, (i == 4 ? "sum sigma_xz" : i == 5 ? "sum sigma_zz" : i == 6 ? "top wall height" : "top wall pressure"), $i, w[i]; bad = 1}
      }
    }
    END {exit bad}' parts/continuity.txt > chain/continuity.err; then
    echo "run-flow.sh: $flow: the state read from a checkpoint is not the one written (contact history lost?): $(head -1 chain/continuity.err)" >&2
    exit 1
  fi
  if [ "$end_stage" != 6 ]; then
    if grep -q "^ERROR" "log.$legname.lammps" 2>/dev/null; then
      echo "run-flow.sh: $flow: LAMMPS stopped on an error: $(grep -m1 '^ERROR' "log.$legname.lammps")" >&2; exit 1
    fi
    echo "run-flow.sh: $flow: leg $leg stopped at stage $end_stage part $end_part (exit $rc); run again to resume" >&2
    exit 75
  fi
  # stopped after the last checkpoint (every part and its layer data done) but before LAMMPS ended: the
  # next leg resumes from that checkpoint and only says CHAIN_DONE
  if [ "$rc" -ne 0 ] && [ "$stop_asked" -eq 1 ]; then
    echo "run-flow.sh: $flow: leg $leg stopped after the chain's last checkpoint (exit $rc); run again to finish" >&2
    exit 75
  fi
  [ "$rc" -eq 0 ] || { echo "run-flow.sh: $flow: lmp exited $rc after the chain finished" >&2; exit 1; }

  # the chain is done: the parts' dumps joined (without NGF_BIN), the legs' logs in one, the wall pressure
  if [ -z "${NGF_BIN:-}" ] && ls parts/dump.part-*.txt.zst > /dev/null 2>&1; then
    # zstd frames concatenate into one valid stream
    cat parts/dump.part-*.txt.zst > "dump.$name.txt.zst.tmp" && mv "dump.$name.txt.zst.tmp" "dump.$name.txt.zst"
    rm -f parts/dump.part-*.txt.zst
  fi
  # log.lammps replaces the legs' logs (kept twice they are the largest part of a long flow's files)
  cat log.leg-*.lammps > log.lammps.tmp && mv log.lammps.tmp log.lammps && rm -f log.leg-*.lammps
  # nothing reads the deck copy again: it is kept as a record of what made the data, packed
  # (tar -xf deck.tar.zst --zstd, or zstd -dc deck.tar.zst | tar -x)
  if [ -d deck ]; then tar -cf - deck | zstd -q -19 -o deck.tar.zst.tmp && mv deck.tar.zst.tmp deck.tar.zst && rm -rf deck; fi
  # a part redone after a stop appears twice: its last line counts; column 5, the contact part (decks
  # from 2026-12-16 on), is the load minus what the wall's own damping carries
  awk '{p[$1] = $4; if (NF >= 5) c[$1] = $5} END {for (k in p) {s += p[k]; n++; if (k in c) {sc += c[k]; nc++}}
       if (n) printf "MEAN_TOP_WALL_PRESSURE %.10g parts %d\n", s / n, n
       if (nc) printf "MEAN_TOP_WALL_CONTACT_PRESSURE %.10g parts %d\n", sc / nc, nc}' \
    parts/wall-pressure.txt >> log.lammps
  grep -q MEAN_TOP_WALL_PRESSURE log.lammps || { echo "run-flow.sh: $flow: no wall pressure of the sampled parts" >&2; exit 1; }
}
# on one line: bash reads a script as it runs, and the file may change before main returns
main "$@"; exit $?
