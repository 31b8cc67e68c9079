#!/usr/bin/env bash
# Stops the incline study's running work before a session ends, keeping the ledger whole: the
# bisections (hstop.sh) and steady runs (steady.sh) first, so that none starts another test, then each
# in.incline lmp; a stopping test cut off is appended to its bracket file as "killed" with the CPU time
# it had used (from /proc), so the CPU counts. The steady flows' chains are stopped through their drivers
# first (their legs' CPU is in the chains' ledgers).
#   studies/incline/stop.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tck=$(getconf CLK_TCK)
# the steady chains (run-incline.sh) stop themselves: SIGTERM to the driver, which stops its lmp and
# writes the leg's ledger line (exit 75; the chain resumes from its last checkpoint)
chains=$(pgrep -f "lammps-inputs/run-incline\.sh" || true)
for p in $chains; do kill -TERM "$p" 2> /dev/null || true; done
for p in $chains; do while kill -0 "$p" 2> /dev/null; do sleep 1; done; echo "stop.sh: chain driver $p stopped"; done
for p in $(pgrep -f "studies/incline/(hstop|steady)\.sh" || true); do kill -STOP "$p" 2> /dev/null || true; done
for p in $(pgrep -x lmp || true); do  # lmp itself, not the time(1) wrapper that starts it
  args=$(tr '\0' ' ' < "/proc/$p/cmdline")
  [[ $args == *in.incline* ]] || continue
  cpu=$(awk -v t="$tck" '{printf "%.1f", ($14 + $15) / t}' "/proc/$p/stat")
  var() { sed -n "s/.*-var $1 \([^ ]*\).*/\1/p" <<<"$args"; }
  theta=$(var theta) n=$(var n_grains)
  # the bracket file of the bisection that ran it (hstop.sh THETA N_LO N_HI OUT.tsv: its 4th argument,
  # a variant's file as well as an angle's), found up the process tree while lmp is alive;
  # data/hstop-THETA.tsv if none
  f=$here/data/hstop-$theta.tsv q=$p
  while [ "$q" -gt 1 ] && q=$(awk '{print $4}' "/proc/$q/stat" 2> /dev/null); do
    mapfile -t a < <(tr '\0' '\n' < "/proc/$q/cmdline")
    if [[ ${a[1]:-} == *hstop.sh ]] && [ -n "${a[5]:-}" ]; then
      f=${a[5]}; [[ $f == /* ]] || f=$(readlink "/proc/$q/cwd")/$f
      break
    fi
  done
  c=$(readlink "/proc/$p/cwd")
  kill -TERM "$p" 2> /dev/null || true
  if [[ $(var flow) == incline-* ]]; then
    # a chain's leg whose driver is gone (run-incline.sh names its flow incline-THETA-N; hstop.sh none):
    # its CPU into the chain's ledger (lmp runs in the chain's directory), as a leg of its own
    printf 'orphan-%s\t%s\t%s\t1\t0\t0\t0\t0\t0\t%s\tkilled\n' "$p" "$(date -u +%FT%TZ)" "$(hostname)" "$cpu" >> "$c/ledger.tsv"
    echo "stop.sh: a leg of the chain in $c without its driver, cut after $cpu CPU s (its ledger)"
  else
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$theta" "$n" 0 killed 0 "$cpu" >> "$f"
    echo "stop.sh: stopping test at $theta degrees, $n grains, cut after $cpu CPU s ($f)"
  fi
done
for p in $(pgrep -f "studies/incline/(hstop|steady)\.sh" || true); do kill -TERM "$p" 2> /dev/null || true; kill -CONT "$p" 2> /dev/null || true; done
