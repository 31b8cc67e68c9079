#!/usr/bin/env bash
# The batch-cluster route (issue 14), for real: a single-node Slurm cluster started here (Debian's
# slurm-wlm and munge, as root), one ci flow made long enough (sampled stage 4.5e5 steps, ~1 min) that a leg
# of one minute cannot finish it, submitted by lammps-inputs/slurm-chain.sh as 6 legs + the finishing job.
# Checks: the first leg was cut by its wall time (SIGTERM from --signal) and a later one resumed; the
# chain finished; the finishing job's profile equals that of the same run made directly (run-flow.sh);
# the layer data have every frame. Exit 77 (ctest: skipped) only where a program is not installed or the
# test is not root, and not even then in CI (CI=true): a skip there would pass a route that was not tested.
# A daemon that is installed and does not start, or a node that does not come up, is a failure with its log.
# Usage: slurm-chain.sh LAMMPS_INPUTS_DIR BUILD_DIR WORKDIR
set -euo pipefail
inputs=$(cd "$1" && pwd) build=$(cd "$2" && pwd) work=$3/slurm-chain
skip() {
  if [ "${CI:-}" = true ]; then echo "slurm-chain: FAILED (CI=true may not skip): $*"; exit 1; fi
  echo "slurm-chain: SKIPPED: $*"; exit 77
}
fail() { echo "slurm-chain: $*"; [ -n "${conf:-}" ] && tail -5 "$work/slurmctld.log" "$work/slurmd.log" 2>/dev/null; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "needs root to start slurmctld, slurmd and munged"
for b in slurmctld slurmd munged sbatch scontrol sinfo; do command -v $b > /dev/null || skip "no $b (apt-get install slurm-wlm munge)"; done
rm -rf "$work" && mkdir -p "$work/state" "$work/spool"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done; wait 2> /dev/null || true; }
trap cleanup EXIT

# munge: its own key, socket and files under the work directory, run as the munge user
mkdir -p "$work/munge" && chown munge: "$work/munge" && chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chown munge: "$work/munge/munge.key" && chmod 400 "$work/munge/munge.key"
sock=$work/munge/munge.socket
runuser -u munge -- munged --key-file "$work/munge/munge.key" --socket "$sock" --pid-file "$work/munge/munged.pid" \
  --log-file "$work/munge/munged.log" --seed-file "$work/munge/munged.seed" --force ||
  { tail -5 "$work/munge/munged.log" 2> /dev/null; fail "munged is installed and does not start (its log above)"; }
pids+=("$(cat "$work/munge/munged.pid")")

host=$(hostname -s)
port=$((17000 + RANDOM % 2000))
conf=$work/slurm.conf
cat > "$conf" <<CONF
ClusterName=ngf-test
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobCompType=jobcomp/filetxt
JobCompLoc=$work/jobcomp.txt
MinJobAge=3600
KillWait=10
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$conf
slurmctld -D -f "$conf" > "$work/slurmctld.out" 2>&1 & pids+=($!)
slurmd -D -f "$conf" > "$work/slurmd.out" 2>&1 & pids+=($!)
up=0
for _ in $(seq 300); do  # up to 60 s
  state=$(sinfo -h -N -o %T 2> /dev/null | head -1 || true)
  [ "$state" = idle ] && { up=1; break; }
  sleep 0.2
done
[ $up -eq 1 ] || fail "the Slurm node did not come up within 60 s (state '${state:-none}'); the daemons' logs:"
echo "slurm-chain: single-node cluster up (slurm $(sinfo -V | awk '{print $2}'), node $host)"

flow=planar-V1
long=(-var steps_sample_min 450000 -var steps_sample_max 450000)
# the direct run, meanwhile (the same arguments, one process to the end)
( NGF_BIN=$build/ngf-bin "$inputs/run-flow.sh" $flow ci "$work/direct" 1 "${long[@]}" > "$work/direct.out" 2>&1 ) &
direct=$!
"$inputs/slurm-chain.sh" --walltime 1 --signal 30 --legs 6 --tools "$build" --lmp "${long[*]}" ci "$work/chain" $flow \
  > "$work/submit.out" || fail "slurm-chain.sh failed: $(cat "$work/submit.out")"
cat "$work/submit.out"
final=$(awk '$2 == "finish" {print $3}' "$work/submit.out")
done_=0
for _ in $(seq 600); do
  st=$(scontrol show job "$final" 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case $st in COMPLETED) done_=1; break ;; FAILED | CANCELLED | TIMEOUT | NODE_FAIL) break ;; esac
  sleep 1
done
wait $direct || fail "direct run failed: $(tail -2 "$work/direct.out")"
[ $done_ -eq 1 ] || { cat "$work/jobcomp.txt" 2> /dev/null; fail "finishing job $final ended '$st'"; }
c=$work/chain/$flow
cat "$c/ledger.tsv"
legs=$(awk -F'\t' '!/^#/' "$c/ledger.tsv" | wc -l)
cut=$(awk -F'\t' '!/^#/ && $11 != 0' "$c/ledger.tsv" | wc -l)
[ "$legs" -ge 2 ] && [ "$cut" -ge 1 ] && [ "$(awk -F'\t' '$1 == "leg-001" {print $11}' "$c/ledger.tsv")" != 0 ] || fail "expected a leg cut by its wall time and a later leg resuming ($legs legs, $cut cut)"
grep -q CHAIN_DONE "$c/log.lammps" || fail "chain not finished"
# layer data: every frame, as in the direct run
h5values() { h5dump -y -w 0 -A 0 -d "$2" "$1" | sed -n '/DATA {/,/}/p' | sed '1d;$d' | tr ',' ' '; }
frames() { for f in "$1"/parts/part-*.bins.h5; do h5values "$f" /frames/timestep; done | tr -s ' \n' ' '; }
[ "$(frames "$c")" = "$(frames "$work/direct")" ] || fail "frames differ from the direct run's"
[ "$(ls "$c"/parts/part-*.bins.h5 | wc -l)" = "$(ls "$work/direct"/parts/part-*.bins.h5 | wc -l)" ] || fail "part count differs"
"$build/ngf-average" -q "$work/direct"/parts/part-*.bins.h5 -o "$work/direct.profile.tsv"
cmp <(grep -v '^#' "$c/profile.tsv") <(grep -v '^#' "$work/direct.profile.tsv") ||
  fail "the chain's profile differs from the direct run's"
echo "slurm-chain: $legs legs ($cut stopped by the wall time and resumed), $(ls "$c"/parts/part-*.bins.h5 | wc -l) parts, profile identical to the direct run's"
echo "slurm-chain: pass"
