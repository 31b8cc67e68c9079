# The checkpoint bookkeeping shared by the chain drivers (run-flow.sh for the 20 flows, run-incline.sh for
# the incline): sourced, never run. A checkpoint is OUTDIR/chain/ckpt_NNNNNN.restart.bin and its state
# file ckpt_NNNNNN.state.lmp, written after the restart (a checkpoint without it is not one), with the
# restart's sha256 in the variable chain_restart_sha256.

# OUTDIR: takes the chain's lock on fd 9, which every child inherits (lmp, its hooks), so that it is held
# until the leg's processes have ended; waits NGF_CHAIN_LOCK_WAIT seconds (20) for it, as the processes of
# a leg just killed let go of it only as they exit. Returns non-zero when another holds it.
chain_lock() {
  exec 9> "$1/chain/lock"
  flock -w "${NGF_CHAIN_LOCK_WAIT:-20}" 9
}

# OUTDIR NGF_BIN [TOOL...]: the leg's own copies of the tools in OUTDIR/chain/tools (a rebuild during a leg
# of hours must not change or break them), and OUTDIR/chain/ngf-bin naming the copy of the first, the
# ngf-bin that part-done.sh runs; non-zero, naming the tool, when one is missing or cannot be copied (a
# part's hook would fail hours in)
chain_copy_tools() {
  local out=$1 t
  mkdir -p "$out/chain/tools"
  for t in "${@:2}"; do
    [ -x "$t" ] || { echo "no $t (build the tools first)" >&2; return 1; }
    cp "$t" "$out/chain/tools/$(basename "$t").new" && mv "$out/chain/tools/$(basename "$t").new" "$out/chain/tools/$(basename "$t")" ||
      { echo "cannot copy $t to $out/chain/tools" >&2; return 1; }
  done
  printf '%s\n' "$out/chain/tools/$(basename "$2")" > "$out/chain/ngf-bin"
}

# STATE: its restart file is there and, where the state has a checksum, matches it
chain_intact() {
  local r=${1%.state.lmp}.restart.bin want
  [ -s "$r" ] || return 1
  want=$(awk '$1 == "variable" && $2 == "chain_restart_sha256" {print $4}' "$1")
  [ -z "$want" ] || [ "$(sha256sum "$r" | cut -c1-64)" = "$want" ]
}

# OUTDIR: the name of the newest intact checkpoint, or none
chain_latest_checkpoint() {
  local s
  for s in $(ls -r "$1"/chain/ckpt_*.state.lmp 2> /dev/null); do
    chain_intact "$s" && { basename "$s" .state.lmp; return; }
  done
  echo none
}

# OUTDIR: a damaged newest checkpoint (its restart missing, cut short or changed) set aside as
# chain/*.damaged, so that the chain goes on from the one before; prints the names set aside
chain_set_aside_damaged() {
  local st b names=
  for st in $(ls -r "$1"/chain/ckpt_*.state.lmp 2> /dev/null); do
    chain_intact "$st" && break
    b=${st%.state.lmp}
    mv "$st" "$b.state.damaged"
    [ ! -e "$b.restart.bin" ] || mv "$b.restart.bin" "$b.restart.damaged"
    names+="${names:+ }$(basename "$b")"
  done
  echo "$names"
}

# STATE KEY: the value of variable KEY in a state file
chain_state_value() { awk -v k="$2" '$1 == "variable" && $2 == k {print $4}' "$1"; }

# FILE: the children's CPU seconds (user + system) in the output of the builtin times (which must run
# in the driver's own shell, not in a $(...) subshell, which has children of its own)
chain_children_cpu() { awk 'NR == 2 {for (i = 1; i <= 2; i++) {split($i, t, /[ms]/); s += t[1] * 60 + t[2]}; printf "%.2f", s}' "$1"; }

# LEGNAME COMMAND...: runs one leg's LAMMPS in the background, so that a signal the driver traps is passed
# on to it at once (the driver's trap kills $child), and waits until it has ended, whatever stopped it.
# Sets leg_rc (its exit status), leg_wall and leg_cpu (seconds: the driver's children, i.e. lmp, the
# part hooks it ran, mpirun's ranks). Call it in the driver's shell (not in $(...)).
chain_run_leg() {
  local name=$1 t0
  shift
  times > "chain/$name.times0"
  t0=$(date +%s.%N)
  set +e
  "$@" &
  child=$!
  wait "$child"; leg_rc=$?
  # a trapped signal ends wait early: wait again until lmp has ended
  while kill -0 "$child" 2> /dev/null; do wait "$child"; leg_rc=$?; done
  set -e
  child=
  leg_wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN {printf "%.2f", b - a}')
  times > "chain/$name.times1"
  leg_cpu=$(awk -v a="$(chain_children_cpu "chain/$name.times0")" -v b="$(chain_children_cpu "chain/$name.times1")" 'BEGIN {printf "%.2f", b - a}')
  rm -f "chain/$name.times0" "chain/$name.times1"
}

# OUTDIR: the next leg's number, after the legs logged (a leg killed before its ledger line still left
# a log) and those in the ledger
chain_next_leg() {
  local legs rows
  legs=$(ls "$1"/log.leg-*.lammps* 2> /dev/null | wc -l)  # (run-incline.sh packs its legs' logs: .zst)
  rows=$([ -s "$1/ledger.tsv" ] && awk '!/^#/' "$1/ledger.tsv" | wc -l || echo 0)
  echo $(( (legs > rows ? legs : rows) + 1 ))
}

# OUTDIR: the ledger's header, if it has none yet (one line per leg follows)
chain_ledger_header() {
  [ -s "$1/ledger.tsv" ] || printf '#leg\tstarted_utc\thost\tnp\tstart_stage\tstart_part\tend_stage\tend_part\twall_s\tcpu_s\texit\n' > "$1/ledger.tsv"
}

# The drivers that run one segment per lmp process, each ending with a checkpoint (run-incline.sh, run-annulus.sh):

# N: every sampled part up to N has its layer data (a leg cut after its checkpoint but before the conversion
# leaves the part's dump: converted here by deck/part-done.sh); prints why and returns 1 when one cannot be
chain_convert_parts() {
  local k
  for ((k = 1; k <= $1; k++)); do
    [ -s "$(printf 'parts/part-%04d.bins.h5' "$k")" ] || deck/part-done.sh "$k" 0 > /dev/null 2>&1 ||
      { echo "part $k: $(cat chain/hook_failed 2> /dev/null || echo 'part-done.sh failed')"; return 1; }
  done
}

# LEGNAME RC CKPT SERIAL: a leg that was to end with checkpoint CKPT (chain/ckpt_NNNNNN, number SERIAL + 1) and whose
# lmp exited RC; prints why and returns 1 when lmp failed (the log's first ERROR line, else its last) or the
# checkpoint is not the newest intact one; else removes the checkpoint before the one before (the one before is
# kept: a damaged newest one falls back on it)
chain_check_segment_leg() {
  local name=$1 rc=$2 ckpt=$3 serial=$4 text
  if [ "$rc" -ne 0 ]; then
    text=$(zstd -dcq "log.$name.lammps.zst" 2> /dev/null || cat "log.$name.lammps" 2> /dev/null || true)
    echo "$name: lmp exited $rc: $(grep -m1 '^ERROR' <<<"$text" || tail -1 <<<"$text")"
    return 1
  fi
  [ "$(chain_latest_checkpoint .)" = "${ckpt#chain/}" ] || { echo "$name ended without its checkpoint $ckpt"; return 1; }
  rm -f "$(printf 'chain/ckpt_%06d' $((serial - 1))).restart.bin" "$(printf 'chain/ckpt_%06d' $((serial - 1))).state.lmp"
}
