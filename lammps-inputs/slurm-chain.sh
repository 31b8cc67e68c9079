#!/usr/bin/env bash
# Submits flows of flows.tsv to Slurm as chains of wall-time-limited legs (the paper's scale needs
# ~1e11 atom-steps per flow: a cluster under a scheduler):
#   slurm-chain.sh [options] SCALE OUTROOT [FLOW ...]        (no FLOW: all 20)
# Per flow, LEGS jobs each run one leg (run-flow.sh: it resumes from the latest checkpoint), every one
# after the one before (--dependency=afterok), then a finishing job that turns any part dumps into
# layer data (ngf-bin) and averages the parts into OUTROOT/FLOW/profile.tsv (ngf-average). A leg is
# sent SIGTERM SIGNAL_S seconds before its wall time (--signal=B:TERM@...); run-flow.sh then stops
# LAMMPS, which loses at most one checkpoint interval, and the leg ends as a success so that the next
# one goes on. A leg started on a finished chain ends at once. A flow whose wall pressure comes from
# another flow (from: in flows.tsv) waits for that flow's finishing job. Resubmitting the same command
# goes on where the chains stand.
# Options (before SCALE):
#   --np N          MPI ranks per leg (default 1; NGF_MPIRUN, e.g. "srun", replaces mpirun)
#   --walltime MIN  minutes per leg (default 120)
#   --legs K        legs submitted per flow (default 4)
#   --signal S      seconds before the wall time that the leg is told to stop (default 120)
#   --tools DIR     directory of ngf-bin, ngf-average and ngf-study (default ../build; "none": no conversion in
#                   the legs, the finishing job needs them then)
#   --sbatch ARGS   further sbatch arguments, e.g. "--partition=long --account=x"
#   --lmp ARGS      lmp arguments for the flows' runs (run-flow.sh's, e.g. "-var kappa 7e4"); a chain keeps
#                   the ones it started with
#   --dry-run       print the sbatch commands, submit nothing
# Prints one line per job: FLOW leg-K|finish JOBID. Exit 2 on a usage error.
set -euo pipefail
main() {
  local here np=1 walltime=120 legs=4 signal=120 tools sbatch_extra="" lmp_args="" dry=0
  here=$(cd "$(dirname "$0")" && pwd)
  tools=$(cd "$here/.." && pwd)/build
  usage() { echo "slurm-chain.sh: $*" >&2; echo "usage: slurm-chain.sh [--np N] [--walltime MIN] [--legs K] [--signal S] [--tools DIR] [--sbatch ARGS] [--lmp ARGS] [--dry-run] SCALE OUTROOT [FLOW ...]" >&2; exit 2; }
  while [ $# -gt 0 ]; do
    case $1 in
      --np) np=${2:-}; shift 2 ;;
      --walltime) walltime=${2:-}; shift 2 ;;
      --legs) legs=${2:-}; shift 2 ;;
      --signal) signal=${2:-}; shift 2 ;;
      --tools) tools=${2:-}; shift 2 ;;
      --sbatch) sbatch_extra=${2:-}; shift 2 ;;
      --lmp) lmp_args=${2:-}; shift 2 ;;
      --dry-run) dry=1; shift ;;
      --) shift; break ;;
      -*) usage "unknown option $1" ;;
      *) break ;;
    esac
  done
  [ $# -ge 2 ] || usage "SCALE and OUTROOT are required"
  local scale=$1 root=$2
  shift 2
  for v in np walltime legs signal; do [[ ${!v} =~ ^[1-9][0-9]*$ ]] || usage "--$v must be a positive integer, not '${!v}'"; done
  [ $((signal)) -lt $((walltime * 60)) ] || usage "--signal $signal s is not inside the wall time of $walltime min"
  [ -f "$here/scale-$scale.lmp" ] || usage "no scale '$scale' (lammps-inputs/scale-$scale.lmp)"
  if [ "$tools" != none ]; then
    [ -x "$tools/ngf-bin" ] && [ -x "$tools/ngf-average" ] && [ -x "$tools/ngf-study" ] || usage "no ngf-bin, ngf-average and ngf-study in $tools (--tools DIR or none)"
    tools=$(cd "$tools" && pwd)
  fi
  mkdir -p "$root"
  root=$(cd "$root" && pwd)
  local flows=("$@")
  [ ${#flows[@]} -gt 0 ] || mapfile -t flows < <(awk -F'\t' '!/^#/ && $1 != "name" {print $1}' "$here/flows.tsv")
  local f
  for f in "${flows[@]}"; do
    awk -F'\t' -v f="$f" '!/^#/ && $1 == f {found = 1} END {exit !found}' "$here/flows.tsv" || usage "no flow '$f' in flows.tsv"
  done
  declare -A finish_job=()
  submit() {  # submit NAME DEPENDENCY SCRIPT: prints the job id
    local name=$1 dep=$2 script=$3 args
    # shellcheck disable=SC2206
    args=(--parsable --job-name "$name" --output "${script%.sh}.%j.out" $sbatch_extra)
    [ -z "$dep" ] || args+=(--dependency "$dep" --kill-on-invalid-dep=yes)
    if [ $dry -eq 1 ]; then
      echo "sbatch ${args[*]} $4 $script" >&2; echo "dry-$name"
    else
      # shellcheck disable=SC2086
      sbatch "${args[@]}" $4 "$script" | cut -d';' -f1
    fi
  }
  for f in "${flows[@]}"; do
    local out=$root/$f dir=$root/$f/slurm
    mkdir -p "$dir"
    # a leg: run-flow.sh in the background so that the SIGTERM Slurm sends to this batch script is
    # passed on at once; exit 75 (stopped, to be resumed) is a success for the dependency chain
    cat > "$dir/leg.sh" <<EOF
#!/usr/bin/env bash
# one leg of $f ($scale), written by slurm-chain.sh
cd "$here"
export NGF_BIN=$([ "$tools" = none ] && echo "" || echo "$tools/ngf-bin")
child= stop=0
trap 'stop=1; [ -z "\$child" ] || kill -TERM "\$child" 2> /dev/null' TERM INT
./run-flow.sh "$f" "$scale" "$out" "$np" $lmp_args &
child=\$!
# a signal before child was set is passed on now
[ "\$stop" -eq 0 ] || kill -TERM "\$child" 2> /dev/null
wait "\$child"; rc=\$?
while kill -0 "\$child" 2> /dev/null; do wait "\$child"; rc=\$?; done
[ "\$rc" -eq 75 ] && { echo "leg stopped before its wall time: the next leg resumes"; exit 0; }
exit "\$rc"
EOF
    # the finishing job: the chain must be done; part dumps left (no tools in the legs) become layer
    # data; the parts are averaged into the flow's profile
    cat > "$dir/finish.sh" <<EOF
#!/usr/bin/env bash
# finishing job of $f ($scale), written by slurm-chain.sh
set -euo pipefail
cd "$out"
[ -s log.lammps ] && grep -q CHAIN_DONE log.lammps || { echo "$f: the chain is not finished after its legs: run slurm-chain.sh again" >&2; exit 1; }
tools=$([ "$tools" = none ] && echo "\${NGF_TOOLS:?set NGF_TOOLS to the directory of ngf-bin}" || echo "$tools")
for d in parts/dump.part-*.txt.zst; do
  [ -e "\$d" ] || continue
  n=\${d#parts/dump.part-}; n=\${n%.txt.zst}
  "\$tools/ngf-bin" --quiet --meta meta.$f.txt "\$d" -o "parts/part-\$n.bins.h5" && rm -f "\$d"
done
if ls parts/part-*.bins.h5 > /dev/null 2>&1; then
  "\$tools/ngf-average" --quiet parts/part-*.bins.h5 -o profile.tsv
else
  "\$tools/ngf-bin" --quiet --meta meta.$f.txt dump.$f.txt.zst -o bins.h5
  "\$tools/ngf-average" --quiet bins.h5 -o profile.tsv
fi
echo "$f: \$(grep -vc '^#' profile.tsv) layers in $out/profile.tsv"
EOF
    chmod +x "$dir/leg.sh" "$dir/finish.sh"
    local dep="" src
    src=$(awk -F'\t' -v f="$f" '!/^#/ && $1 == f && $4 ~ /^from:/ {sub("from:", "", $4); print $4}' "$here/flows.tsv")
    if [ -n "$src" ]; then
      [ -n "${finish_job[$src]:-}" ] && dep="afterok:${finish_job[$src]}"
      [ -n "$dep" ] || [ -s "$root/$src/log.lammps" ] || usage "$f needs $src: submit both, or $src first"
    fi
    local k id
    for k in $(seq "$legs"); do
      id=$(submit "$f-leg$k" "$dep" "$dir/leg.sh" "--time=$walltime --ntasks=$np --signal=B:TERM@$signal")
      echo "$f leg-$k $id"
      dep="afterok:$id"
    done
    id=$(submit "$f-finish" "$dep" "$dir/finish.sh" "--time=10 --ntasks=1")
    echo "$f finish $id"
    finish_job[$f]=$id
  done
}
# on one line: bash reads a script as it runs, and the file may change before main returns
main "$@"; exit $?
