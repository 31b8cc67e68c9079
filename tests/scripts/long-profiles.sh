#!/usr/bin/env bash
# The 20 bundled long profiles (data-samples/profiles-long) are what ngf-average makes of the committed
# parts (data-samples/long/*/parts) today: each is recomputed with the options and parts its own command
# line names, and the tables must be identical, every line but the two of provenance (version, command).
# Usage: long-profiles.sh SOURCE_DIR TOOLS_DIR WORKDIR
set -euo pipefail
root=$1 tools=$2 work=$3
mkdir -p "$work"
cd "$root"
n=0 bad=0
for p in data-samples/profiles-long/*.profile.tsv; do
  flow=$(basename "$p" .profile.tsv)
  # the recorded command, with today's ngf-average and without its -o
  read -r -a args < <(sed -n 's/^# command: //p' "$p" | head -1)
  [ "${#args[@]}" -gt 1 ] || { echo "long-profiles: $p: no '# command:' line"; exit 1; }
  [ "$(basename "${args[0]}")" = ngf-average ] || { echo "long-profiles: $p: made by ${args[0]}, not ngf-average"; exit 1; }
  run=("$tools/ngf-average" -q)
  parts=0
  for ((i = 1; i < ${#args[@]}; i++)); do
    case ${args[i]} in
      -o | --output) i=$((i + 1)) ;;
      *) run+=("${args[i]}"); case ${args[i]} in */parts/*.bins.h5) parts=$((parts + 1)) ;; esac ;;
    esac
  done
  [ "$parts" -gt 0 ] || { echo "long-profiles: $p: its command names no committed parts"; exit 1; }
  out=$work/$flow.profile.tsv
  rc=0
  "${run[@]}" -o "$out" 2> "$work/$flow.err" || rc=$?
  # exit 3: the equilibrium check failed, which the bundled profile records as well (planar-V16)
  [ $rc -eq 0 ] || [ $rc -eq 3 ] || { echo "long-profiles: $flow: ngf-average exit $rc: $(head -3 "$work/$flow.err")"; exit 1; }
  if ! diff <(grep -v -e '^# ngf-average ' -e '^# command: ' "$p") <(grep -v -e '^# ngf-average ' -e '^# command: ' "$out") > "$work/$flow.diff"; then
    echo "long-profiles: $flow: the profile from its $parts parts differs from $p:"; head -6 "$work/$flow.diff"
    bad=$((bad + 1))
  fi
  n=$((n + 1))
done
[ "$n" -eq 20 ] || { echo "long-profiles: $n bundled long profiles, expected 20"; exit 1; }
[ "$bad" -eq 0 ] || exit 1
echo "long-profiles: all $n bundled long profiles recomputed from their committed parts, tables identical"
